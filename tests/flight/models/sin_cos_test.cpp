// sin_cos for double against the C library's sin and cos (within 1 ulp on the model's angle
// range, exact quadrants and symmetries), the fallback outside, and the AD path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "gnc/models/autodiff.hpp"
#include "gnc/models/sin_cos.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;

namespace {
std::int64_t ulps(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  return ia > ib ? ia - ib : ib - ia;
}
}  // namespace

TEST(SinCos, WithinOneUlpOfTheLibraryOnTheModelRange) {
  std::mt19937_64 g(9);
  std::int64_t worst = 0;
  double worst_abs = 0.0;
  for (int k = 0; k < 400000; ++k) {
    const double x = gm::test::uniform(g, -7.0, 7.0);
    double s, c;
    gm::sin_cos(x, s, c);
    const double rs = std::sin(x), rc = std::cos(x);
    worst_abs = std::max(worst_abs, std::max(std::fabs(s - rs), std::fabs(c - rc)));
    if (std::fabs(rs) > 1e-3) worst = std::max(worst, ulps(s, rs));  // near zeros: absolute
    if (std::fabs(rc) > 1e-3) worst = std::max(worst, ulps(c, rc));
  }
  EXPECT_LE(worst, 1);
  EXPECT_LE(worst_abs, 2.3e-16);
}

TEST(SinCos, QuadrantsZerosAndSymmetry) {
  double s, c;
  gm::sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  for (int q = -8; q <= 8; ++q) {  // near the multiples of pi/2
    const double x = q * (gm::kPi / 2.0);
    gm::sin_cos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 1e-15) << q;
    EXPECT_NEAR(c, std::cos(x), 1e-15) << q;
    double s2, c2;
    gm::sin_cos(-x, s2, c2);
    EXPECT_EQ(s2, -s) << q;
    EXPECT_EQ(c2, c) << q;
  }
}

TEST(SinCos, OutsideTheRangeAndNonFiniteUseTheLibrary) {
  double s, c;
  gm::sin_cos(3e7, s, c);
  EXPECT_EQ(s, std::sin(3e7));
  EXPECT_EQ(c, std::cos(3e7));
  gm::sin_cos(NAN, s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(SinCos, AutoDiffScalarsGetTheirOwnSinAndCos) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const AD x(0.7, 1, 0);
  AD s, c;
  gm::sin_cos(x, s, c);
  EXPECT_DOUBLE_EQ(s.value(), std::sin(0.7));
  EXPECT_DOUBLE_EQ(s.derivatives()[0], std::cos(0.7));
  EXPECT_DOUBLE_EQ(c.derivatives()[0], -std::sin(0.7));
}
