// Deadband, bearing and the bank-reversal state machine (Section 3.1.4).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "gnc/guidance/lateral_logic.hpp"

namespace gnc::guidance {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

TEST(Deadband, NarrowsLinearlyWithVelocity) {
  const DeadbandConfig c{6 * kDeg, 2 * kDeg, 5000.0, 1000.0};
  EXPECT_DOUBLE_EQ(deadband_half_width(c, 6000.0), 6 * kDeg);
  EXPECT_DOUBLE_EQ(deadband_half_width(c, 500.0), 2 * kDeg);
  EXPECT_NEAR(deadband_half_width(c, 3000.0), 4 * kDeg, 1e-15);
  EXPECT_NEAR(deadband_half_width(c, 2000.0), 3 * kDeg, 1e-15);
}

TEST(Bearing, KnownDirections) {
  EXPECT_NEAR(bearing_to(0, 0, 10 * kDeg, 0), 90 * kDeg, 1e-12);   // east along the equator
  EXPECT_NEAR(bearing_to(0, 0, -10 * kDeg, 0), -90 * kDeg, 1e-12);
  EXPECT_NEAR(bearing_to(0, 10 * kDeg, 0, 20 * kDeg), 0.0, 1e-12);  // north along a meridian
  EXPECT_NEAR(std::fabs(bearing_to(0, 20 * kDeg, 0, 10 * kDeg)), kPi, 1e-12);
  // From 25 N the great circle to a point due east starts north of east.
  EXPECT_LT(bearing_to(0, 25 * kDeg, 11.3 * kDeg, 25 * kDeg), 90 * kDeg);
}

// The haversine central angle against the angle between the two unit vectors (acos of their dot
// product, an independent formula, accurate away from 0 and pi), and exact cases: a quarter
// meridian, a point with itself, antipodes (clamped: pi, not NaN).
TEST(CentralAngle, AgreesWithTheUnitVectorAngle) {
  auto unit = [](double lon, double lat) {
    return std::array<double, 3>{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  };
  for (double lon : {-2.0, 0.0, 0.3, 1.7})
    for (double lat : {-1.2, 0.0, 0.4}) {
      const auto a = unit(0.2, 0.4), b = unit(lon, lat);
      const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      EXPECT_NEAR(central_angle(0.2, 0.4, lon, lat), std::acos(dot), 1e-7) << lon << " " << lat;
      EXPECT_NEAR(central_angle(0.2, 0.4, lon, lat), central_angle(lon, lat, 0.2, 0.4), 1e-15);
    }
  EXPECT_NEAR(central_angle(0.5, 0.0, 0.5, kPi / 2), kPi / 2, 1e-15);
  EXPECT_EQ(central_angle(0.5, 0.3, 0.5, 0.3), 0.0);
  EXPECT_NEAR(central_angle(0.0, 0.0, kPi, 0.0), kPi, 1e-7);
}

TEST(WrapAngle, IntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
}

TEST(BankSignLogic, FirstSignTurnsTowardsTheTarget) {
  BankSignLogic a;
  EXPECT_EQ(a.update(+1 * kDeg, 5 * kDeg), -1);  // heading right of the target: turn left
  BankSignLogic b;
  EXPECT_EQ(b.update(-1 * kDeg, 5 * kDeg), 1);
  EXPECT_EQ(a.reversals(), 0);
  EXPECT_EQ(b.reversals(), 0);
}

TEST(BankSignLogic, CrossingTheDeadbandFlipsExactlyOnce) {
  BankSignLogic s;
  const double w = 4 * kDeg;
  s.update(-2 * kDeg, w);  // starts turning right (+1); the error grows
  ASSERT_EQ(s.sign(), 1);
  int flips = 0, last = s.sign();
  // Error ramps from -2 to +7 deg and stays beyond the deadband for a while.
  for (int k = 0; k <= 90; ++k) {
    const double e = (-2.0 + 0.1 * k) * kDeg;
    const int sg = s.update(e, w);
    if (sg != last) ++flips;
    last = sg;
    if (e <= w) {
      EXPECT_EQ(sg, 1) << "no reversal inside the deadband, e=" << e / kDeg;
    }
  }
  for (int k = 0; k < 50; ++k) s.update(7 * kDeg, w);
  EXPECT_EQ(flips, 1);
  EXPECT_EQ(s.sign(), -1);
  EXPECT_EQ(s.reversals(), 1);
}

TEST(BankSignLogic, HysteresisHoldsTheSignInsideTheDeadband) {
  BankSignLogic s;
  const double w = 3 * kDeg;
  s.update(-1 * kDeg, w);               // +1
  s.update(3.5 * kDeg, w);              // leaves on the right: -1
  ASSERT_EQ(s.sign(), -1);
  // Back inside and across zero to just short of the left edge: the sign is held.
  for (double e = 3.5; e >= -2.9; e -= 0.1) EXPECT_EQ(s.update(e * kDeg, w), -1);
  EXPECT_EQ(s.reversals(), 1);
  // Leaving on the left while turning left: second reversal.
  EXPECT_EQ(s.update(-3.1 * kDeg, w), 1);
  EXPECT_EQ(s.reversals(), 2);
  // Leaving on the left while already turning right: no reversal.
  EXPECT_EQ(s.update(-5 * kDeg, w), 1);
  EXPECT_EQ(s.reversals(), 2);
}

}  // namespace
}  // namespace gnc::guidance
