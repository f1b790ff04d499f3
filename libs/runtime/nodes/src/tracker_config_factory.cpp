#include "gnc/nodes/tracker_config_factory.hpp"

#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

#include "gnc/models/constants.hpp"

namespace gnc::nodes {

namespace {
constexpr double kDeg = models::kDegToRad;
using Setter = std::function<void(guidance::DragTrackerConfig&, double)>;

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> m = {
      {"omega_per_jkg", [](auto& c, double v) { c.omega_per_jkg = v; }},
      {"damping", [](auto& c, double v) { c.damping = v; }},
      {"integral_pole_ratio", [](auto& c, double v) { c.integral_pole_ratio = v; }},
      {"relative_error",
       [](auto& c, double v) {
         if (v != 0.0 && v != 1.0) throw std::invalid_argument("guidance.tracking.parameters.relative_error: must be 0 or 1");
         c.relative_error = v == 1.0;
       }},
      {"feedback_limit", [](auto& c, double v) { c.feedback_limit = v; }},
      {"max_time_frequency_rad_s", [](auto& c, double v) { c.max_time_frequency_rad_s = v; }},
      {"bank_min_deg", [](auto& c, double v) { c.bank_min_rad = v * kDeg; }},
      {"bank_max_deg", [](auto& c, double v) { c.bank_max_rad = v * kDeg; }},
      {"engage_drag_mps2", [](auto& c, double v) { c.engage_drag_mps2 = v; }},
      {"blend_full_fraction", [](auto& c, double v) { c.blend.full_fraction = v; }},
      {"blend_start_fraction", [](auto& c, double v) { c.blend.start_fraction = v; }},
      {"deadband_high_deg", [](auto& c, double v) { c.deadband.width_high_rad = v * kDeg; }},
      {"deadband_low_deg", [](auto& c, double v) { c.deadband.width_low_rad = v * kDeg; }},
      {"deadband_velocity_high_mps", [](auto& c, double v) { c.deadband.velocity_high_mps = v; }},
      {"deadband_velocity_low_mps", [](auto& c, double v) { c.deadband.velocity_low_mps = v; }},
  };
  return m;
}
}  // namespace

const std::vector<std::string>& tracking_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [k, v] : setters()) n.push_back(k);
    return n;
  }();
  return names;
}

guidance::DragTrackerConfig make_tracker_config(const scenario::Scenario& s) {
  guidance::DragTrackerConfig c;
  c.target_longitude_rad = s.target.longitude_deg * kDeg;
  c.target_latitude_rad = s.target.latitude_deg * kDeg;
  for (const auto& [name, value] : s.guidance.tracking.parameters) {
    const auto it = setters().find(name);
    if (it == setters().end()) throw std::invalid_argument("guidance.tracking.parameters." + name + ": unknown drag-tracker parameter");
    it->second(c, value);
  }
  if (!s.guidance.tracking.drag_feedback) c.engage_drag_mps2 = std::numeric_limits<double>::infinity();  // never
  const char* bad = guidance::check_config(c);
  if (bad && *bad) throw std::invalid_argument(std::string("guidance.tracking: invalid drag-tracker configuration (") + bad + ")");
  return c;
}

}  // namespace gnc::nodes
