// Equidistribution of the local error (Remark 5.84) on a synthetic error model e = (d h)^5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gnc/entry_ocp/grid_refinement.hpp"

namespace {
double density(double tau) { return 1.0 + 30.0 * std::exp(-50.0 * (tau - 0.3) * (tau - 0.3)); }
std::vector<double> model_errors(const std::vector<double>& t) {
  std::vector<double> e;
  for (size_t i = 0; i + 1 < t.size(); ++i) e.push_back(std::pow(density(0.5 * (t[i] + t[i + 1])) * (t[i + 1] - t[i]), 5));
  return e;
}
double ratio(const std::vector<double>& e) {
  const auto [mn, mx] = std::minmax_element(e.begin(), e.end());
  return *mx / *mn;
}
}  // namespace

TEST(EntryGridRefinement, EquidistributesAModelError) {
  std::vector<double> t = gnc::sensitivity::equidistant_grid(81);
  const double r0 = ratio(model_errors(t));
  double before = 0;
  for (double e : model_errors(t)) before = std::max(before, e);
  for (int pass = 0; pass < 3; ++pass) t = gnc::entry_ocp::equidistribute(t, model_errors(t));
  ASSERT_EQ(t.size(), 81u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t.back(), 1.0);
  for (size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
  const std::vector<double> e = model_errors(t);
  EXPECT_GT(r0, 1e6);
  EXPECT_LT(ratio(e), 1.5);
  // Equal errors minimise the largest: it drops by orders of magnitude.
  EXPECT_LT(*std::max_element(e.begin(), e.end()), before / 100);
}

TEST(EntryGridRefinement, RejectsMismatchedSizes) {
  EXPECT_THROW(gnc::entry_ocp::equidistribute({0.0, 0.5, 1.0}, {1.0}), std::invalid_argument);
}
