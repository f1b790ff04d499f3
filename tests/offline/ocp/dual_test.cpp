// The AD scalars against hand-derived first and second derivatives.
#include "gnc/ocp/dual.hpp"

#include <gtest/gtest.h>

#include <cmath>

using gnc::ocp::ad::Dual1;
using gnc::ocp::ad::Dual2;

TEST(Dual, ProductQuotientAndAbs) {
  const double a = 0.7, b = -1.3;
  const Dual2 x = Dual2::variable(a, 0, 2), y = Dual2::variable(b, 1, 2);
  const Dual2 f = x * abs(y) * y - y / x + 2.0;  // -x y^2 - y/x + 2 for y < 0
  EXPECT_DOUBLE_EQ(f.v, a * std::fabs(b) * b - b / a + 2.0);
  EXPECT_NEAR(f.g[0], -b * b + b / (a * a), 1e-14);
  EXPECT_NEAR(f.g[1], -2 * a * b - 1 / a, 1e-14);
  EXPECT_NEAR(f.H(0, 0), -2 * b / (a * a * a), 1e-13);
  EXPECT_NEAR(f.H(0, 1), -2 * b + 1 / (a * a), 1e-13);
  EXPECT_NEAR(f.H(1, 0), f.H(0, 1), 0.0);
  EXPECT_NEAR(f.H(1, 1), -2 * a, 1e-14);
}

TEST(Dual, ElementaryFunctions) {
  const double a = 0.4;
  const Dual2 x = Dual2::variable(a, 0, 1);
  struct Case {
    Dual2 f;
    double d1, d2;
  };
  const Case cases[] = {
      {sin(x), std::cos(a), -std::sin(a)},
      {cos(x), -std::sin(a), -std::cos(a)},
      {exp(x * 2.0), 2 * std::exp(2 * a), 4 * std::exp(2 * a)},
      {log(x), 1 / a, -1 / (a * a)},
      {sqrt(x), 0.5 / std::sqrt(a), -0.25 / std::pow(a, 1.5)},
      {pow(x, 3.0), 3 * a * a, 6 * a},
      {atan(x), 1 / (1 + a * a), -2 * a / std::pow(1 + a * a, 2)},
      {tanh(x), 1 - std::pow(std::tanh(a), 2), -2 * std::tanh(a) * (1 - std::pow(std::tanh(a), 2))},
      {asin(x), 1 / std::sqrt(1 - a * a), a / std::pow(1 - a * a, 1.5)},
      {1.0 / x, -1 / (a * a), 2 / (a * a * a)},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(c.f.g[0], c.d1, 1e-13);
    EXPECT_NEAR(c.f.H(0, 0), c.d2, 1e-12);
  }
}

TEST(Dual, Atan2InAllQuadrants) {
  for (double ang : {0.3, 1.4, 2.5, -2.0, -0.7}) {
    const double yv = 2.0 * std::sin(ang), xv = 2.0 * std::cos(ang);
    const Dual2 y = Dual2::variable(yv, 0, 2), x = Dual2::variable(xv, 1, 2);
    const Dual2 t = atan2(y, x);
    const double r2 = xv * xv + yv * yv;
    EXPECT_NEAR(t.v, std::atan2(yv, xv), 1e-15);
    EXPECT_NEAR(t.g[0], xv / r2, 1e-14);
    EXPECT_NEAR(t.g[1], -yv / r2, 1e-14);
    EXPECT_NEAR(t.H(0, 1), (yv * yv - xv * xv) / (r2 * r2), 1e-13);
  }
}

TEST(Dual, ConstantsCarryNoDerivatives) {
  const Dual1 c(3.0);
  const Dual1 x = Dual1::variable(2.0, 0, 1);
  EXPECT_TRUE(c.constant());
  EXPECT_DOUBLE_EQ((c * x).g[0], 3.0);
  EXPECT_DOUBLE_EQ((c - x).g[0], -1.0);
  EXPECT_TRUE((c * c + 1.0).constant());
}
