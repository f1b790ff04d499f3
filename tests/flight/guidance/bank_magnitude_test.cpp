// Bank magnitude (3.41) and saturation (3.42-3.43) with margins.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/guidance/bank_magnitude.hpp"

namespace gnc::guidance {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(BankMagnitude, InvertsVerticalLiftInsideTheLimits) {
  for (double u : {-0.15, -0.05, 0.0, 0.07, 0.18}) {
    const BankMagnitude b = bank_magnitude(u, 0.2, 10 * kDeg, 170 * kDeg);
    EXPECT_EQ(b.saturation, 0);
    EXPECT_NEAR(0.2 * std::cos(b.bank_rad), u, 1e-15);  // (3.23)
    EXPECT_NEAR(b.lod_vertical, u, 1e-15);
  }
  EXPECT_NEAR(bank_magnitude(0.0, 0.2, 0.0, 3.14159265358979323846).bank_rad, 90 * kDeg, 1e-15);
}

TEST(BankMagnitude, SaturatesAtTheMarginsNotAtFullLift) {
  const BankMagnitude up = bank_magnitude(0.5, 0.2, 10 * kDeg, 170 * kDeg);
  EXPECT_EQ(up.saturation, 1);
  EXPECT_DOUBLE_EQ(up.bank_rad, 10 * kDeg);
  EXPECT_NEAR(up.lod_vertical, 0.2 * std::cos(10 * kDeg), 1e-15);
  const BankMagnitude down = bank_magnitude(-0.5, 0.2, 10 * kDeg, 170 * kDeg);
  EXPECT_EQ(down.saturation, -1);
  EXPECT_DOUBLE_EQ(down.bank_rad, 170 * kDeg);
  // Just inside the margin: 0.2 cos(10 deg) = 0.19696 is the largest unsaturated command.
  EXPECT_EQ(bank_magnitude(0.1969, 0.2, 10 * kDeg, 170 * kDeg).saturation, 0);
  EXPECT_EQ(bank_magnitude(0.1970, 0.2, 10 * kDeg, 170 * kDeg).saturation, 1);
}

TEST(BankMagnitude, WithoutMarginIsThesisSaturation) {
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(bank_magnitude(0.3, 0.2, 0.0, pi).bank_rad, 0.0);   // (3.43a)
  EXPECT_EQ(bank_magnitude(-0.3, 0.2, 0.0, pi).bank_rad, pi);   // (3.43b)
}

TEST(BankMagnitude, NoLiftAuthorityIsLiftNeutral) {
  EXPECT_DOUBLE_EQ(bank_magnitude(0.1, 0.0, 10 * kDeg, 170 * kDeg).bank_rad, 90 * kDeg);
  EXPECT_DOUBLE_EQ(bank_magnitude(std::nan(""), 0.2, 10 * kDeg, 170 * kDeg).bank_rad, 90 * kDeg);
  EXPECT_EQ(bank_magnitude(0.1, -0.1, 10 * kDeg, 170 * kDeg).saturation, 0);
}

}  // namespace
}  // namespace gnc::guidance
