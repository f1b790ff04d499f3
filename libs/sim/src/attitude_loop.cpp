#include "gnc/sim/attitude_loop.hpp"

#include <cmath>

namespace gnc::sim {

double wrap_angle(double d) {
  const double two_pi = 6.283185307179586;
  d = std::fmod(d, two_pi);
  if (d > M_PI) d -= two_pi;
  if (d <= -M_PI) d += two_pi;
  return d;
}

AttitudeRates attitude_rates(const AttitudeLoopConfig& c, double bank_cmd, double bank,
                             double bank_rate, double error_integral) {
  const double e = wrap_angle(bank_cmd - bank);
  const double rate_des = c.max_rate * std::tanh((c.kp * e + c.ki * error_integral) / c.max_rate);
  const double accel = c.max_accel * std::tanh(c.kd * (rate_des - bank_rate) / c.max_accel);
  return {bank_rate, accel, e};
}

}  // namespace gnc::sim
