#include "gnc/campaign/guidance_modes.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "gnc/nodes/reference_design.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"

namespace gnc::campaign {

namespace {
constexpr double kDeg = 57.295779513082320876798;
}

const std::vector<std::string>& known_mode_names() {
  static const std::vector<std::string> names = {"fixed_reference", "open_loop"};
  return names;
}

std::vector<scenario::BankPoint> nominal_bank_schedule(const scenario::Scenario& base) {
  const nodes::ReferenceDesign d = nodes::design_fixed_reference(base, nodes::make_tracker_config(base));
  const msg::ReferenceTrajectory& r = d.reference;
  std::vector<scenario::BankPoint> out;
  for (size_t i = 0; i < r.time_s.size() && i < r.bank_rad.size(); ++i) {
    if (!out.empty() && !(r.time_s[i] > out.back().time_s)) continue;  // strictly increasing times
    out.push_back({r.time_s[i], std::clamp(r.bank_rad[i] * kDeg, -180.0, 180.0)});
  }
  if (out.empty()) throw std::runtime_error("the fixed reference design gave no bank samples");
  return out;
}

std::vector<GuidanceMode> make_modes(const std::vector<std::string>& names, const scenario::Scenario& base) {
  std::vector<GuidanceMode> modes;
  std::shared_ptr<const std::vector<scenario::BankPoint>> schedule;
  for (const std::string& n : names) {
    for (const GuidanceMode& m : modes)
      if (m.name == n) throw std::invalid_argument("guidance mode given twice: " + n);
    if (n == "fixed_reference") {
      modes.push_back({n, [](scenario::Scenario& s) { s.guidance.trajectory_update.mode = scenario::UpdateMode::Fixed; }});
    } else if (n == "open_loop") {
      if (!schedule) schedule = std::make_shared<const std::vector<scenario::BankPoint>>(nominal_bank_schedule(base));
      modes.push_back({n, [schedule](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::OpenLoop;
                         s.guidance.open_loop.schedule = *schedule;
                       }});
    } else {
      std::string known;
      for (const std::string& k : known_mode_names()) known += (known.empty() ? "" : ", ") + k;
      throw std::invalid_argument("unknown guidance mode '" + n + "' (known: " + known + ")");
    }
  }
  if (modes.empty()) throw std::invalid_argument("no guidance mode given");
  return modes;
}

}  // namespace gnc::campaign
