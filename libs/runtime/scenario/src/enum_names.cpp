#include "enum_names.hpp"

#include <stdexcept>

namespace gnc::scenario {

const std::vector<std::pair<std::string, AtmosphereVariant>>& variant_names() {
  static const std::vector<std::pair<std::string, AtmosphereVariant>> n{
      {"nominal", AtmosphereVariant::Nominal},
      {"cold_clear", AtmosphereVariant::ColdClear},
      {"warm_dusty", AtmosphereVariant::WarmDusty}};
  return n;
}

const std::vector<std::pair<std::string, WindModel>>& wind_model_names() {
  static const std::vector<std::pair<std::string, WindModel>> n{
      {"none", WindModel::None},
      {"constant", WindModel::Constant},
      {"table", WindModel::Table},
      {"sine", WindModel::Sine}};
  return n;
}

const std::vector<std::pair<std::string, GuidanceTarget>>& guidance_target_names() {
  static const std::vector<std::pair<std::string, GuidanceTarget>> n{
      {"native", GuidanceTarget::Native}, {"leon2-qemu", GuidanceTarget::Leon2Qemu}};
  return n;
}

const std::vector<std::pair<std::string, GuestLoss>>& guest_loss_names() {
  static const std::vector<std::pair<std::string, GuestLoss>> n{
      {"end_run", GuestLoss::EndRun}, {"keep_last_trajectory", GuestLoss::KeepLastTrajectory}};
  return n;
}

const std::vector<std::pair<std::string, UpdateMode>>& update_mode_names() {
  static const std::vector<std::pair<std::string, UpdateMode>> n{
      {"fixed", UpdateMode::Fixed},
      {"open_loop", UpdateMode::OpenLoop},
      {"sensitivity", UpdateMode::Sensitivity},
      {"predictor_corrector", UpdateMode::PredictorCorrector}};
  return n;
}

const std::vector<std::pair<std::string, FixedReference>>& fixed_reference_names() {
  static const std::vector<std::pair<std::string, FixedReference>> n{
      {"design", FixedReference::Design}, {"catalog", FixedReference::Catalog}};
  return n;
}

const std::vector<std::pair<std::string, CatalogPlanet>>& catalog_planet_names() {
  static const std::vector<std::pair<std::string, CatalogPlanet>> n{{"non_rotating", CatalogPlanet::NonRotating},
                                                                    {"rotating", CatalogPlanet::Rotating},
                                                                    {"rotating_j2", CatalogPlanet::RotatingJ2}};
  return n;
}

const std::vector<std::pair<std::string, ReversalPath>>& reversal_path_names() {
  static const std::vector<std::pair<std::string, ReversalPath>> n{
      {"lift_up", ReversalPath::LiftUp}, {"shortest", ReversalPath::Shortest}};
  return n;
}

const std::vector<std::pair<std::string, ExternalRole>>& external_role_names() {
  static const std::vector<std::pair<std::string, ExternalRole>> n{
      {"trajectory_update", ExternalRole::TrajectoryUpdate}, {"drag_tracking", ExternalRole::DragTracking}};
  return n;
}

namespace {
template <class E>
const char* name_of(const std::vector<std::pair<std::string, E>>& names, E v) {
  for (const auto& [name, e] : names)
    if (e == v) return name.c_str();
  return "?";
}
}  // namespace

const char* to_string(AtmosphereVariant v) { return name_of(variant_names(), v); }
const char* to_string(WindModel m) { return name_of(wind_model_names(), m); }
const char* to_string(GuidanceTarget t) { return name_of(guidance_target_names(), t); }
const char* to_string(GuestLoss l) { return name_of(guest_loss_names(), l); }
const char* to_string(SecurityMode m) {
  return m == SecurityMode::Off ? "off" : m == SecurityMode::Keystore ? "keystore" : "ephemeral";
}
const char* to_string(UpdateMode m) { return name_of(update_mode_names(), m); }
const char* to_string(FixedReference r) { return name_of(fixed_reference_names(), r); }
const char* to_string(CatalogPlanet p) { return name_of(catalog_planet_names(), p); }
const char* to_string(ReversalPath r) { return name_of(reversal_path_names(), r); }
const char* to_string(ExternalRole r) { return name_of(external_role_names(), r); }

void add_external_role(Scenario& s, const std::string& name) {
  std::string names;
  for (const auto& [n, role] : external_role_names()) {
    names += (names.empty() ? "" : ", ") + n;
    if (n != name) continue;
    for (ExternalRole r : s.guidance.external)
      if (r == role) return;
    s.guidance.external.push_back(role);
    return;
  }
  throw std::invalid_argument("no external role '" + name + "' (there are " + names + ")");
}

}  // namespace gnc::scenario
