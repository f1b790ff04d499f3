// The "half" degree of freedom: the bank angle realised through a lagging attitude loop
// (Section 6.5.1: a PID controller tracks the guidance command). The flight computer's model of
// the actuator loop: the truth simulation integrates it (sim::truth_rates) and the on-board
// predictor flies it (trajectory_update::Predictor). Cascaded and smoothly
// saturated so that CVODE sees a Lipschitz right-hand side:
//   outer (PI on the angle error e):
//     rate_des = max_rate * tanh((kp e + ki int_e) / max_rate)
//   inner (D, on the rate):
//     sigma_ddot = max_accel * tanh(kd (rate_des - sigma_dot) / max_accel)
// |sigma_dot| stays below max_rate (up to the overshoot of the inner loop), |sigma_ddot| below
// max_accel. Small errors: sigma_ddot = kd (kp e + ki int_e - sigma_dot), a linear PID loop
// with natural frequency sqrt(kd kp) and damping kd / (2 sqrt(kd kp)) for ki = 0.
// The error: through lift-up (default), e = sigma_cmd - wrap(sigma), both in (-pi, pi], so the bank
// moves between them without passing |sigma| = pi: a reversal from +100 to -100 deg rolls through
// 0 (lift-up), not through 180 deg (lift-down, a dive at peak dynamic pressure). Within 10 deg of
// the command the error is the short one, so that a command at or near +-180 deg (an open-loop
// schedule may ask for it) is held across the wrap instead of starting a full roll. Shortest: e =
// wrap(sigma_cmd - sigma), the smaller roll, through 180 deg when |sigma| > 90 deg.
#pragma once

namespace gnc::guidance {

struct AttitudeLoopConfig {
  double kp = 1.0;          // 1/s, angle error -> rate demand
  double ki = 0.0;          // 1/s^2, integrated angle error -> rate demand
  double kd = 4.0;          // 1/s, rate error -> acceleration
  double max_rate = 0.2618;   // rad/s (15 deg/s)
  double max_accel = 0.0873;  // rad/s^2 (5 deg/s^2)
  bool through_lift_up = true;  // false: the shortest way
};

struct AttitudeRates {
  double bank_rate;      // d sigma / dt
  double bank_accel;     // d sigma_dot / dt
  double error;          // d int_e / dt
};

AttitudeRates attitude_rates(const AttitudeLoopConfig& c, double bank_cmd, double bank,
                             double bank_rate, double error_integral);

}  // namespace gnc::guidance
