#include "gnc/guidance/drag_tracker_config.hpp"

#include <cmath>

namespace gnc::guidance {

const char* check_config(const DragTrackerConfig& c) {
  constexpr double kPi = 3.14159265358979323846;
  if (!(c.omega_per_jkg > 0.0)) return "omega_per_jkg must be > 0";
  if (!(c.damping > 0.0)) return "damping must be > 0";
  if (!(c.integral_pole_ratio >= 0.0)) return "integral_pole_ratio must be >= 0";
  if (!(c.feedback_limit > 0.0)) return "feedback_limit must be > 0";
  if (!(c.max_time_frequency_rad_s > 0.0)) return "max_time_frequency_rad_s must be > 0";
  if (!(c.bank_min_rad >= 0.0 && c.bank_min_rad < c.bank_max_rad && c.bank_max_rad <= kPi))
    return "bank_min_rad, bank_max_rad must satisfy 0 <= bank_min_rad < bank_max_rad <= pi";
  if (!(c.altitude_window_m >= 0.0)) return "altitude_window_m must be >= 0";
  if (!(c.engage_drag_mps2 > 0.0)) return "engage_drag_mps2 must be > 0";
  if (const char* bad = check_blend(c.blend); *bad) return bad;
  if (!(c.deadband.width_high_rad >= 0.0 && c.deadband.width_low_rad >= 0.0))
    return "deadband widths must be >= 0";
  if (!(c.deadband.velocity_low_mps < c.deadband.velocity_high_mps))
    return "deadband.velocity_low_mps must be < deadband.velocity_high_mps";
  if (!(std::isfinite(c.target_longitude_rad) && std::fabs(c.target_latitude_rad) <= 0.5 * kPi))
    return "target_longitude_rad/target_latitude_rad out of range";
  return "";
}

}  // namespace gnc::guidance
