// Gains of the energy-domain error dynamics (3.33, 3.36): the closed-loop error decays along the
// flight (decreasing energy) at the designed rates; the thesis's positive gains read literally
// would make it grow.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Core>

#include "gnc/guidance/tracking_gains.hpp"
#include "gnc/models/rk4.hpp"

namespace gnc::guidance {
namespace {

using Error = Eigen::Vector3d;  // (dD, dD', J)

// Integrates e'' = -K_P e - K_D e' - K_I J, J' = e (3.36 with the integral) from E0 down by span.
Error fly_error(const TrackingGains& g, double span, Error x) {
  const auto f = [&](double, const Error& y) {
    Error dy;
    dy << y[1], -g.kp * y[0] - g.kd * y[1] - g.ki * y[2], y[0];
    return dy;
  };
  const int n = 4000;
  return models::rk4_integrate(f, 0.0, x, -span / n, n);  // dE < 0: along the flight
}

TEST(TrackingGains, PolynomialCoefficients) {
  const TrackingGains g = tracking_gains(2e-6, 0.7, 0.25);
  const double w = 2e-6, p = 0.5e-6;
  EXPECT_NEAR(g.kp, w * w + 2 * 0.7 * w * p, 1e-30);
  EXPECT_NEAR(g.kd, -(2 * 0.7 * w + p), 1e-20);
  EXPECT_NEAR(g.ki, -p * w * w, 1e-36);
}

TEST(TrackingGains, ErrorDecaysAlongTheFlightAtTheDesignedRate) {
  const double w = 2e-6, zeta = 0.7;
  const TrackingGains g = tracking_gains(w, zeta, 0.0);  // no integral: a damped oscillator
  Error x0(1.0, 0.0, 0.0);
  // After 5/(zeta w) of flight energy the envelope is exp(-5) = 0.0067.
  const Error x = fly_error(g, 5.0 / (zeta * w), x0);
  EXPECT_LT(std::fabs(x[0]), 0.012);
  EXPECT_GT(std::fabs(x[0]) + std::fabs(x[1]) / w, 1e-4);  // not trivially zero
  // Analytic solution of e'' + 2 zeta w e' + w^2 e = 0 in s = E0 - E, e(0) = 1, e'(0) = 0.
  const double s = 1.0 / w, wd = w * std::sqrt(1 - zeta * zeta);
  const double exact = std::exp(-zeta * w * s) * (std::cos(wd * s) + zeta * w / wd * std::sin(wd * s));
  EXPECT_NEAR(fly_error(g, s, x0)[0], exact, 1e-9);
}

TEST(TrackingGains, IntegralRemovesAConstantDisturbance) {
  // A constant unmodelled D'' offset d: e'' = -K_P e - K_D e' - K_I J + d. With K_I the error
  // returns to zero; without it, it settles at d / K_P.
  const double w = 2e-6, d = 1e-12;
  for (double ratio : {0.0, 0.25}) {
    const TrackingGains g = tracking_gains(w, 0.7, ratio);
    const auto f = [&](double, const Error& y) {
      Error dy;
      dy << y[1], -g.kp * y[0] - g.kd * y[1] - g.ki * y[2] + d, y[0];
      return dy;
    };
    const double span = 60.0 / w;
    const Error x = models::rk4_integrate(f, 0.0, Error(Error::Zero()), -span / 20000, 20000);
    if (ratio == 0.0) {
      EXPECT_NEAR(x[0], d / g.kp, 1e-3 * d / g.kp);
    } else {
      EXPECT_LT(std::fabs(x[0]), 1e-3 * d / g.kp);
    }
  }
}

TEST(TrackingGains, LiteralPositiveGainsDivergeAlongTheFlight) {
  const TrackingGains g = tracking_gains(2e-6, 0.7, 0.25);
  TrackingGains literal{std::fabs(g.kp), std::fabs(g.kd), std::fabs(g.ki)};
  const Error x = fly_error(literal, 5.0 / (0.7 * 2e-6), Error(1.0, 0.0, 0.0));
  EXPECT_GT(std::fabs(x[0]), 10.0);
}

}  // namespace
}  // namespace gnc::guidance
