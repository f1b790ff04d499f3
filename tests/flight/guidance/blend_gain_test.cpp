// The gain s(D) of the two-degree-of-freedom blend (6.36): limits, the documented quintic
// smoothstep, monotonicity and C2 smoothness (finite differences), the range from the
// reference's peak drag, and the configuration check.
#include "gnc/guidance/blend_gain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace gnc::guidance {
namespace {

TEST(BlendGain, ReachesOneAtHalfThePeakDragByDefault) {
  const BlendRange r = blend_range(BlendConfig{}, 120.0);
  EXPECT_EQ(r.full_mps2, 60.0);  // Section 6.4: one at 50 % of the expected maximal acceleration
  EXPECT_EQ(r.start_mps2, 0.0);
  EXPECT_EQ(blend_gain(r, 60.0), 1.0);
  EXPECT_EQ(blend_gain(r, 500.0), 1.0);
  EXPECT_EQ(blend_gain(r, 0.0), 0.0);
  EXPECT_EQ(blend_gain(r, -1.0), 0.0);
  EXPECT_EQ(blend_gain(r, std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_DOUBLE_EQ(blend_gain(r, 30.0), 0.5);  // symmetric about the middle
  // Low drag: s ~ 10 x^3, the hypersonic phase is flown on u_ref.
  EXPECT_NEAR(blend_gain(r, 0.6), 10.0 * 1e-6, 2e-7);
}

TEST(BlendGain, IsTheQuinticSmoothstepBetweenStartAndFull) {
  BlendConfig c;
  c.full_fraction = 0.4;
  c.start_fraction = 0.25;
  const BlendRange r = blend_range(c, 100.0);
  EXPECT_DOUBLE_EQ(r.full_mps2, 40.0);
  EXPECT_DOUBLE_EQ(r.start_mps2, 10.0);
  EXPECT_EQ(blend_gain(r, 10.0), 0.0);
  for (double x : {0.1, 0.3, 0.7, 0.9}) {
    const double s = x * x * x * (6.0 * x * x - 15.0 * x + 10.0);
    EXPECT_NEAR(blend_gain(r, 10.0 + 30.0 * x), s, 1e-14) << x;
  }
}

TEST(BlendGain, IsMonotoneAndSmoothAtBothEnds) {
  const BlendRange r = blend_range(BlendConfig{}, 100.0);  // 0 .. 50 m/s^2
  double prev = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    const double s = blend_gain(r, 0.06 * i);
    EXPECT_GE(s, prev);
    prev = s;
  }
  // Slope and curvature vanish at D_1 from below (and are zero above): C2 join.
  const double h = 1e-3;
  const double d1 = (blend_gain(r, 50.0) - blend_gain(r, 50.0 - h)) / h;
  const double d2 = (blend_gain(r, 50.0) - 2.0 * blend_gain(r, 50.0 - h) + blend_gain(r, 50.0 - 2.0 * h)) / (h * h);
  EXPECT_LT(std::fabs(d1), 1e-6);
  EXPECT_LT(std::fabs(d2), 1e-4);
  // Largest slope in the middle: 15/8 / (D_1 - D_0).
  const double mid = (blend_gain(r, 25.0 + h) - blend_gain(r, 25.0 - h)) / (2.0 * h);
  EXPECT_NEAR(mid, 1.875 / 50.0, 1e-8);
}

TEST(BlendGain, BadConfigurationIsNamed) {
  EXPECT_STREQ(check_blend(BlendConfig{}), "");
  BlendConfig c;
  c.full_fraction = 0.0;
  EXPECT_NE(std::strstr(check_blend(c), "full_fraction"), nullptr);
  c = BlendConfig{};
  c.start_fraction = 1.0;
  EXPECT_NE(std::strstr(check_blend(c), "start_fraction"), nullptr);
}

}  // namespace
}  // namespace gnc::guidance
