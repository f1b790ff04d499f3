#include "gnc/guidance/natural_spline.hpp"

#include <utility>

namespace gnc::guidance {

NaturalSpline::NaturalSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)), m_(x_.size(), 0.0) {
  const std::size_t n = x_.size();
  if (n < 3) return;  // two points: a straight line (m = 0)
  // Tridiagonal system for the interior second derivatives (Thomas algorithm):
  // h_{i-1} m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_i m_{i+1} = 6 (s_i - s_{i-1}), s_i = dy_i / h_i.
  std::vector<double> diag(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x_[i] - x_[i - 1];
    const double h1 = x_[i + 1] - x_[i];
    diag[i] = 2.0 * (h0 + h1);
    rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
  }
  for (std::size_t i = 2; i + 1 < n; ++i) {
    const double lower = x_[i] - x_[i - 1];  // coefficient of m_{i-1} in row i
    const double w = lower / diag[i - 1];    // upper coefficient of row i-1 is also h_{i-1}
    diag[i] -= w * lower;
    rhs[i] -= w * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    const double upper = x_[i + 1] - x_[i];
    m_[i] = (rhs[i] - upper * m_[i + 1]) / diag[i];
    if (i == 1) break;
  }
}

std::size_t NaturalSpline::interval(double x) const {
  std::size_t lo = 0, hi = x_.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (x_[mid] <= x) lo = mid; else hi = mid;
  }
  return lo;
}

SplinePoint NaturalSpline::eval(double x) const {
  if (x <= x_.front()) return {y_.front(), 0.0, 0.0};
  if (x >= x_.back()) return {y_.back(), 0.0, 0.0};
  const std::size_t i = interval(x);
  const double h = x_[i + 1] - x_[i];
  const double a = (x_[i + 1] - x) / h;
  const double b = (x - x_[i]) / h;
  const double m0 = m_[i], m1 = m_[i + 1];
  SplinePoint p;
  p.value = a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
  p.d1 = (y_[i + 1] - y_[i]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
  p.d2 = a * m0 + b * m1;
  return p;
}

}  // namespace gnc::guidance
