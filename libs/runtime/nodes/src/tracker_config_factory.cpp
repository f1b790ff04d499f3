#include "gnc/nodes/tracker_config_factory.hpp"

#include <limits>
#include <stdexcept>

#include "gnc/models/constants.hpp"

namespace gnc::nodes {

guidance::DragTrackerConfig make_tracker_config(const scenario::Scenario& s) {
  constexpr double kDeg = models::kDegToRad;
  guidance::DragTrackerConfig c;
  c.target_longitude_rad = s.target.longitude_deg * kDeg;
  c.target_latitude_rad = s.target.latitude_deg * kDeg;
  const scenario::TrackingParameters& p = s.guidance.tracking.parameters;
  if (p.omega_per_jkg) c.omega_per_jkg = *p.omega_per_jkg;
  if (p.damping) c.damping = *p.damping;
  if (p.integral_pole_ratio) c.integral_pole_ratio = *p.integral_pole_ratio;
  if (p.relative_error) c.relative_error = *p.relative_error;
  if (p.feedback_limit) c.feedback_limit = *p.feedback_limit;
  if (p.max_time_frequency_rad_s) c.max_time_frequency_rad_s = *p.max_time_frequency_rad_s;
  if (p.bank_min_deg) c.bank_min_rad = *p.bank_min_deg * kDeg;
  if (p.bank_max_deg) c.bank_max_rad = *p.bank_max_deg * kDeg;
  if (p.engage_drag_mps2) c.engage_drag_mps2 = *p.engage_drag_mps2;
  if (p.blend_full_fraction) c.blend.full_fraction = *p.blend_full_fraction;
  if (p.blend_start_fraction) c.blend.start_fraction = *p.blend_start_fraction;
  if (p.deadband_high_deg) c.deadband.width_high_rad = *p.deadband_high_deg * kDeg;
  if (p.deadband_low_deg) c.deadband.width_low_rad = *p.deadband_low_deg * kDeg;
  if (p.deadband_velocity_high_mps) c.deadband.velocity_high_mps = *p.deadband_velocity_high_mps;
  if (p.deadband_velocity_low_mps) c.deadband.velocity_low_mps = *p.deadband_velocity_low_mps;
  if (!s.guidance.tracking.drag_feedback) c.engage_drag_mps2 = std::numeric_limits<double>::infinity();  // never
  const char* bad = guidance::check_config(c);
  if (bad && *bad) throw std::invalid_argument(std::string("invalid drag-tracker configuration (") + bad + ")");
  return c;
}

}  // namespace gnc::nodes
