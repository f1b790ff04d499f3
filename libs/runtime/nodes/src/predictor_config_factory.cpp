#include "gnc/nodes/predictor_config_factory.hpp"

#include "gnc/models/constants.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/sim/environment_simulation.hpp"

namespace gnc::nodes {

namespace {
constexpr double kDeg = models::kDegToRad;
}  // namespace

trajectory_update::PredictorStart nominal_start(const scenario::Scenario& s) {
  scenario::Scenario nominal = s;
  nominal.perturbations = scenario::Perturbations{};
  const models::StateVector<double> e = sim::entry_state(nominal);
  trajectory_update::PredictorStart x;
  x.altitude_m = e[models::kH];
  x.longitude_rad = e[models::kLon];
  x.latitude_rad = e[models::kLat];
  x.velocity_mps = e[models::kV];
  x.flight_path_rad = e[models::kGamma];
  x.heading_rad = e[models::kChi];
  x.bank_rad = s.attitude.initial_bank_deg * kDeg;
  return x;
}

trajectory_update::PredictorConfig predictor_config(const scenario::Scenario& s) {
  const scenario::PredictorCorrector& pc = s.guidance.trajectory_update.predictor_corrector;
  trajectory_update::PredictorConfig c;
  c.model = make_guidance_model(s);
  c.model.planet = sim::scenario_planet(s);  // as fly_design: the scenario's rotation and J2
  c.stop_energy_jkg = scenario::stop_energy_jkg(s);
  c.step_s = pc.step_s;
  c.ratio_height_m = pc.ratio_height_m;
  c.attitude = sim::make_attitude_config(s.attitude);
  c.entry_longitude_rad = s.entry.longitude_deg * kDeg;
  c.entry_latitude_rad = s.entry.latitude_deg * kDeg;
  c.target_longitude_rad = s.target.longitude_deg * kDeg;
  c.target_latitude_rad = s.target.latitude_deg * kDeg;
  c.target_altitude_m = s.target.altitude_m;
  c.max_time_s = s.stop.max_time_s;
  c.altitude_floor_m = s.stop.altitude_floor_m;
  c.lateral = make_tracker_config(s);
  c.nominal_start = nominal_start(s);
  return c;
}

trajectory_update::PredictorCorrectorOptions predictor_corrector_options(const scenario::Scenario& s) {
  const scenario::PredictorCorrector& pc = s.guidance.trajectory_update.predictor_corrector;
  return {pc.factor_gain, static_cast<int>(pc.max_iterations), pc.tolerance_km, pc.altitude_weight};
}

trajectory_update::UpdateThresholds update_thresholds(const scenario::Scenario& s) {
  const scenario::Asynchronous& a = s.guidance.trajectory_update.asynchronous;
  return {a.position_error_km, a.drag_error_fraction};
}

}  // namespace gnc::nodes
