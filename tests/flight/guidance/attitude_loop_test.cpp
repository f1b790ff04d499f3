#include "gnc/guidance/attitude_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gnc::guidance;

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

namespace {
// The most extreme |bank| met on a reversal from +sigma to -sigma (fine explicit Euler, 60 s), and
// the bank at the end.
struct Reversal {
  double min_abs_deg = 1e9, max_abs_deg = 0.0, end_deg = 0.0;
};
Reversal reverse(const AttitudeLoopConfig& c, double sigma_deg) {
  const double k = M_PI / 180.0, dt = 1e-3;
  double s = sigma_deg * k, sd = 0, ie = 0;
  Reversal out;
  for (int i = 0; i < 60000; ++i) {
    const AttitudeRates r = attitude_rates(c, -sigma_deg * k, s, sd, ie);
    s += dt * r.bank_rate;
    sd += dt * r.bank_accel;
    ie += dt * r.error;
    const double a = std::fabs(std::remainder(s, 2 * M_PI)) / k;
    out.min_abs_deg = std::min(out.min_abs_deg, a);
    out.max_abs_deg = std::max(out.max_abs_deg, a);
  }
  out.end_deg = std::remainder(s, 2 * M_PI) / k;
  return out;
}
}  // namespace

// A reversal from +120 to -120 deg: through lift-up (|sigma| passes 0, never near 180 deg) by
// default; the shortest way passes 180 deg (lift-down). Both settle on the command.
TEST(AttitudeLoop, ReversalPathThroughLiftUpOrShortest) {
  AttitudeLoopConfig lift_up;
  const Reversal a = reverse(lift_up, 120.0);
  EXPECT_LT(a.min_abs_deg, 0.5);
  EXPECT_LT(a.max_abs_deg, 125.0);  // the overshoot of the saturated 240 deg roll: 1.8 deg
  EXPECT_NEAR(a.end_deg, -120.0, 1e-4);

  AttitudeLoopConfig shortest;
  shortest.through_lift_up = false;
  const Reversal b = reverse(shortest, 120.0);
  EXPECT_GT(b.max_abs_deg, 179.5);
  EXPECT_GT(b.min_abs_deg, 115.0);
  EXPECT_NEAR(b.end_deg, -120.0, 1e-4);

  // Below 90 deg both ways are the same roll.
  shortest.through_lift_up = false;
  const Reversal c = reverse(lift_up, 60.0), d = reverse(shortest, 60.0);
  EXPECT_NEAR(c.min_abs_deg, d.min_abs_deg, 1e-12);
  EXPECT_NEAR(c.end_deg, d.end_deg, 1e-12);
}

// A command of 180 deg (full lift-down, as an open-loop schedule may ask) reached from 150 deg
// through lift-up settles there: across the wrap the error is the short one near the command, so
// an overshoot past 180 deg does not start a full roll back through 0.
TEST(AttitudeLoop, LiftUpPathHoldsACommandAtOneEighty) {
  AttitudeLoopConfig c;
  const double k = M_PI / 180.0, dt = 1e-3;
  double s = 150.0 * k, sd = 0.2, ie = 0;  // rolling towards 180 deg at 11 deg/s: it overshoots
  double min_abs = 1e9, max_abs = 0.0;
  for (int i = 0; i < 60000; ++i) {
    const AttitudeRates r = attitude_rates(c, M_PI, s, sd, ie);
    s += dt * r.bank_rate;
    sd += dt * r.bank_accel;
    ie += dt * r.error;
    min_abs = std::min(min_abs, std::fabs(std::remainder(s, 2 * M_PI)));
    max_abs = std::max(max_abs, std::fabs(s));
  }
  EXPECT_GT(max_abs, M_PI);              // it did pass 180 deg
  EXPECT_GT(min_abs, 140.0 * k);         // and never rolled back towards lift-up
  EXPECT_NEAR(std::fabs(std::remainder(s, 2 * M_PI)), M_PI, 1e-6);
}
