#include "gnc/campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gnc::campaign {

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double sample_std(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double percentile(std::vector<double> x, double p) {
  if (x.empty()) throw std::invalid_argument("percentile of no values");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("percentile outside [0, 1]");
  std::sort(x.begin(), x.end());
  const double h = static_cast<double>(x.size() - 1) * p;  // type 7
  const size_t i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= x.size()) return x.back();
  return x[i] + (h - static_cast<double>(i)) * (x[i + 1] - x[i]);
}

Stats describe(const std::vector<double>& x) {
  Stats s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  s.mean = mean(x);
  s.std = sample_std(x);
  std::vector<double> a(x.size());
  std::transform(x.begin(), x.end(), a.begin(), [](double v) { return std::fabs(v); });
  s.p50 = percentile(a, 0.50);
  s.p95 = percentile(a, 0.95);
  s.p99 = percentile(a, 0.99);
  s.p997 = percentile(a, 0.997);
  s.max = *std::max_element(a.begin(), a.end());
  const double m = std::fabs(s.mean);
  s.normal_1s = m + s.std;
  s.normal_2s = m + 2.0 * s.std;
  s.normal_3s = m + 3.0 * s.std;
  return s;
}

}  // namespace gnc::campaign
