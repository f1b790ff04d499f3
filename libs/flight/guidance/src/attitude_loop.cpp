#include "gnc/guidance/attitude_loop.hpp"

#include <cmath>

#include "gnc/guidance/lateral_logic.hpp"

namespace gnc::guidance {

namespace {
constexpr double kNearCommand_rad = 10.0 * 3.14159265358979323846 / 180.0;
}  // namespace

AttitudeRates attitude_rates(const AttitudeLoopConfig& c, double bank_cmd, double bank,
                             double bank_rate, double error_integral) {
  // Through lift-up: the plain difference in (-pi, pi], except near the command, where the short
  // way is taken so that a command at or next to +-pi is held across the wrap (no full roll).
  const double shortest = wrap_angle(bank_cmd - bank);
  const double e =
      c.through_lift_up && std::fabs(shortest) > kNearCommand_rad ? bank_cmd - wrap_angle(bank) : shortest;
  const double rate_des = c.max_rate * std::tanh((c.kp * e + c.ki * error_integral) / c.max_rate);
  const double accel = c.max_accel * std::tanh(c.kd * (rate_des - bank_rate) / c.max_accel);
  return {bank_rate, accel, e};
}

}  // namespace gnc::guidance
