// Campaign statistics against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "gnc/campaign/statistics.hpp"

namespace gc = gnc::campaign;

TEST(CampaignStatistics, MeanAndSampleStd) {
  // x = 2 4 4 4 5 5 7 9: mean 5, squared deviations sum 32, std = sqrt(32 / 7).
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(gc::mean(x), 5.0);
  EXPECT_DOUBLE_EQ(gc::sample_std(x), std::sqrt(32.0 / 7.0));
  EXPECT_EQ(gc::sample_std({3.0}), 0.0);
}

TEST(CampaignStatistics, PercentileType7) {
  // Sorted 1 2 3 4 (given unsorted): h = 3 p. p50: h = 1.5 -> 2.5; p95: h = 2.85 -> 3.85;
  // p0 -> 1, p1 -> 4; p997: h = 2.991 -> 3.991.
  const std::vector<double> x = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(gc::percentile(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(gc::percentile(x, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(gc::percentile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(gc::percentile(x, 1.0), 4.0);
  EXPECT_NEAR(gc::percentile(x, 0.997), 3.991, 1e-12);
  EXPECT_DOUBLE_EQ(gc::percentile({7.0}, 0.99), 7.0);
  EXPECT_THROW(gc::percentile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(gc::percentile(x, 1.5), std::invalid_argument);
}

TEST(CampaignStatistics, DescribeSignedValues) {
  // x = -3 -1 1 5: mean 0.5, deviations -3.5 -1.5 0.5 4.5, squares 12.25 2.25 0.25 20.25 = 35,
  // std = sqrt(35 / 3). |x| sorted 1 1 3 5: p50 (h 1.5) = 2, p95 (h 2.85) = 4.7, max 5.
  const gc::Stats s = gc::describe({-3, -1, 1, 5});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(35.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.p50, 2.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.7);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.normal_1s, 0.5 + std::sqrt(35.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.normal_2s, 0.5 + 2.0 * std::sqrt(35.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.normal_3s, 0.5 + 3.0 * std::sqrt(35.0 / 3.0));
  EXPECT_EQ(gc::describe({}).n, 0);
}

TEST(CampaignStatistics, NormalBoundsUseTheMagnitudeOfTheMean) {
  // Table 6.5 style: downrange mean -2.4, std 3.8 -> the bounds are 2.4 + k 3.8.
  const gc::Stats s = gc::describe({-6.2, 1.4});  // mean -2.4, std sqrt(2 * 3.8^2) / 1 = 5.374
  EXPECT_NEAR(s.mean, -2.4, 1e-12);
  EXPECT_NEAR(s.normal_2s, 2.4 + 2.0 * s.std, 1e-12);
}
