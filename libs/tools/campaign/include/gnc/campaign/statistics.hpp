// Sample statistics of a campaign (docs/montecarlo.md):
// - mean, std: the sample standard deviation with n - 1 in the denominator (0 for n < 2);
// - percentile(p): linear interpolation between order statistics (Hyndman-Fan type 7, numpy's
//   default): with x sorted and h = (n - 1) p, x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]);
// - normal bounds as Table 6.5 gives them: |mean| + k std for k = 1, 2, 3 (68 / 95 / 99.7 %).
// Percentiles and max describe |x| (the size of an error), mean and std the signed x.
#pragma once

#include <vector>

namespace gnc::campaign {

struct Stats {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;
  double p50 = 0.0;
  double p95 = 0.0;
  double p99 = 0.0;
  double p997 = 0.0;
  double max = 0.0;
  double normal_1s = 0.0;
  double normal_2s = 0.0;
  double normal_3s = 0.0;
};

double mean(const std::vector<double>& x);
double sample_std(const std::vector<double>& x);
// p in [0, 1]; x need not be sorted; throws std::invalid_argument for an empty x or p outside [0, 1].
double percentile(std::vector<double> x, double p);
// All of Stats for x (n = 0: every field 0).
Stats describe(const std::vector<double>& x);

}  // namespace gnc::campaign
