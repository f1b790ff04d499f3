#include "gnc/campaign/guidance_modes.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "gnc/campaign/oracle_mode.hpp"
#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/nodes/reference_design.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"

namespace gnc::campaign {

namespace {
constexpr double kDeg = 57.295779513082320876798;
}

const std::vector<std::string>& known_mode_names() {
  static const std::vector<std::string> names = {"two_dof", "fixed_reference", "open_loop", "predictor_corrector",
                                                      "hybrid", "fixed_design", "oracle", "two_dof_rotating"};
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

std::vector<GuidanceMode> make_modes(const std::vector<std::string>& names, const scenario::Scenario& base,
                                     std::ostream* progress) {
  std::vector<GuidanceMode> modes;
  std::shared_ptr<const std::vector<scenario::BankPoint>> schedule;
  auto nominal_schedule = [&] {
    if (!schedule) schedule = std::make_shared<const std::vector<scenario::BankPoint>>(nominal_bank_schedule(base));
    return schedule;
  };
  std::string catalog, rotating_catalog;  // resolved on first use
  auto resolved = [&](std::string& file, scenario::CatalogPlanet planet) {
    if (file.empty()) {
      scenario::Scenario s = base;
      s.guidance.trajectory_update.mode = scenario::UpdateMode::Sensitivity;
      s.guidance.trajectory_update.catalog_planet = planet;
      file = catalog_cache::resolve_catalog(s, progress).string();
    }
    return file;
  };
  auto resolved_catalog = [&] { return resolved(catalog, base.guidance.trajectory_update.catalog_planet); };
  auto resolved_rotating_catalog = [&] { return resolved(rotating_catalog, scenario::CatalogPlanet::RotatingJ2); };
  for (size_t i = 0; i < names.size(); ++i) {  // every name checked before any costly preparation
    const std::vector<std::string>& known = known_mode_names();
    if (std::find(known.begin(), known.end(), names[i]) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument("unknown guidance mode '" + names[i] + "' (known: " + list + ")");
    }
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) != names.begin() + static_cast<long>(i))
      throw std::invalid_argument("guidance mode given twice: " + names[i]);
  }
  for (const std::string& n : names) {
    if (n == "two_dof") {
      modes.push_back({n, [file = resolved_catalog()](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::Sensitivity;
                         s.guidance.trajectory_update.catalog = file;
                       }});
    } else if (n == "two_dof_rotating") {
      modes.push_back({n, [file = resolved_rotating_catalog()](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::Sensitivity;
                         s.guidance.trajectory_update.catalog_planet = scenario::CatalogPlanet::RotatingJ2;
                         s.guidance.trajectory_update.catalog = file;
                       }});
    } else if (n == "fixed_reference") {
      modes.push_back({n, [file = resolved_catalog()](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::Fixed;
                         s.guidance.trajectory_update.fixed_reference = scenario::FixedReference::Catalog;
                         s.guidance.trajectory_update.catalog = file;
                       }});
    } else if (n == "fixed_design") {
      modes.push_back({n, [](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::Fixed;
                         s.guidance.trajectory_update.fixed_reference = scenario::FixedReference::Design;
                       }});
    } else if (n == "predictor_corrector") {
      modes.push_back({n, [](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::PredictorCorrector;
                         // The plan's bank profile is flown directly, as the NPC of Section 3.2.2
                         // commands its corrected control: the tracker's drag feedback never
                         // engages (measured: 11.1 km mean against 18.8 with the feedback, 100
                         // cases, docs/predictor_corrector.md).
                         s.guidance.tracking.drag_feedback = false;
                       }});
    } else if (n == "hybrid") {
      modes.push_back({n, [file = resolved_catalog()](scenario::Scenario& s) {
                         scenario::TrajectoryUpdate& u = s.guidance.trajectory_update;
                         u.mode = scenario::UpdateMode::Sensitivity;
                         u.catalog = file;
                         // Theta's full step when it converges, else the predictor-corrector's
                         // plan; flown directly as the predictor_corrector mode flies its plans
                         // (docs/two_dof.md, "Predictor-corrector fallback").
                         u.sensitivity.partial_steps = false;
                         u.sensitivity.predictor_corrector_fallback = true;
                         s.guidance.tracking.drag_feedback = false;
                       }});
    } else if (n == "open_loop") {
      modes.push_back({n, [schedule = nominal_schedule()](scenario::Scenario& s) {
                         s.guidance.trajectory_update.mode = scenario::UpdateMode::OpenLoop;
                         s.guidance.open_loop.schedule = *schedule;
                       }});
    } else if (n == "oracle") {
      // The open-loop nominal schedule is the oracle's fallback (it is never worse than it).
      modes.push_back(make_oracle_mode(base, nominal_schedule(), progress));
    }
  }
  if (modes.empty()) throw std::invalid_argument("no guidance mode given");
  return modes;
}

}  // namespace gnc::campaign
