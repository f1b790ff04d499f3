#include "gnc/sim/attitude_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gnc::sim;

// Small errors: the loop is the linear PD loop sigma'' = kd (kp e - sigma').
TEST(AttitudeLoop, LinearForSmallErrors) {
  AttitudeLoopConfig c;
  const double e = 1e-6, rate = 2e-7;
  const AttitudeRates r = attitude_rates(c, e, 0.0, rate, 0.0);
  // tanh(x) = x (1 - x^2/3 + ...): relative deviation below 1e-9 at these amplitudes.
  EXPECT_NEAR(r.bank_accel, c.kd * (c.kp * e - rate), 1e-9 * std::fabs(r.bank_accel));
  EXPECT_DOUBLE_EQ(r.bank_rate, rate);
  EXPECT_DOUBLE_EQ(r.error, e);
}

// A 120 deg step, integrated with a fine explicit Euler: rate and acceleration stay inside the
// limits, the bank settles on the command, and a reversal takes the short way round.
TEST(AttitudeLoop, StepResponseRespectsLimitsAndSettles) {
  AttitudeLoopConfig c;
  double s = M_PI / 3, sd = 0, ie = 0;
  const double cmd = -M_PI / 3, dt = 1e-3;
  double max_rate = 0, max_accel = 0;
  for (int i = 0; i < 60000; ++i) {
    const AttitudeRates r = attitude_rates(c, cmd, s, sd, ie);
    max_rate = std::max(max_rate, std::fabs(sd));
    max_accel = std::max(max_accel, std::fabs(r.bank_accel));
    s += dt * r.bank_rate;
    sd += dt * r.bank_accel;
    ie += dt * r.error;
    ASSERT_GT(s, -M_PI / 3 - 0.05);  // short way: never goes round through 180 deg
    ASSERT_LT(s, M_PI / 3 + 1e-9);
  }
  EXPECT_LE(max_accel, c.max_accel * (1 + 1e-12));
  EXPECT_LE(max_rate, c.max_rate * 1.001);
  EXPECT_NEAR(s, cmd, 1e-6);
}
