#include "gnc/sim/attitude_loop.hpp"

#include <cmath>

#include "gnc/guidance/lateral_logic.hpp"

namespace gnc::sim {

AttitudeRates attitude_rates(const AttitudeLoopConfig& c, double bank_cmd, double bank,
                             double bank_rate, double error_integral) {
  const double e = c.through_lift_up ? bank_cmd - guidance::wrap_angle(bank) : guidance::wrap_angle(bank_cmd - bank);
  const double rate_des = c.max_rate * std::tanh((c.kp * e + c.ki * error_integral) / c.max_rate);
  const double accel = c.max_accel * std::tanh(c.kd * (rate_des - bank_rate) / c.max_accel);
  return {bank_rate, accel, e};
}

}  // namespace gnc::sim
