// RK4: fourth-order convergence on y' = y cos t (exact y = exp(sin t)).
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/rk4.hpp"

TEST(Rk4, FourthOrderConvergence) {
  const auto f = [](double t, const double& y) { return y * std::cos(t); };
  const double exact = std::exp(std::sin(2.0));
  const double e1 = std::abs(gnc::models::rk4_integrate(f, 0.0, 1.0, 0.1, 20) - exact);
  const double e2 = std::abs(gnc::models::rk4_integrate(f, 0.0, 1.0, 0.05, 40) - exact);
  EXPECT_LT(e1, 1e-5);
  EXPECT_NEAR(e1 / e2, 16.0, 1.5);
}
