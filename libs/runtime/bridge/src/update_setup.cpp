#include "gnc/bridge/update_setup.hpp"

#include <filesystem>
#include <stdexcept>

#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/nodes/predictor_config_factory.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::bridge {

wire::UpdateSetup make_update_setup(const scenario::Scenario& s, const std::string& catalog_file,
                                    wire::CatalogSource source, std::uint32_t address) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(catalog_file, ec);
  if (ec) throw std::runtime_error("leon2 bridge: cannot read the catalog " + catalog_file + ": " + ec.message());
  if (bytes > 0xFFFFFFFFu) throw std::runtime_error("leon2 bridge: the catalog " + catalog_file + " exceeds 4 GiB");
  wire::UpdateSetup u;
  u.target_velocity_mps = s.target.velocity_mps;  // as nodes::make_entry_problem
  const entry::TerminalTarget t = nodes::entry_target(s);
  u.target_altitude_m = t.h;
  u.target_longitude_rad = t.lon;
  u.target_latitude_rad = t.lat;
  u.nominal_mass_kg = s.vehicle.mass_kg;
  u.period_ticks = scenario::update_period_ticks(s);
  u.latency_ticks = scenario::update_latency_ticks(s);
  u.catalog_source = source;
  u.catalog_address = address;
  u.catalog_bytes = static_cast<std::uint32_t>(bytes);
  const Eigen::VectorXd p0 = nodes::nominal_entry_parameters(s);
  u.p0.assign(p0.data(), p0.data() + p0.size());
  const trajectory_update::OnlineUpdateOptions o = nodes::online_update_options(s);
  u.keep_reference_crossrange = o.keep_reference_crossrange;
  u.activate_bounds = o.activate_bounds;
  u.partial_steps = o.partial_steps;
  const models::Planet planet = nodes::catalog_planet(s);
  u.planet_rotation = planet.rotation;
  u.planet_j2 = planet.j2_on;
  return u;
}

wire::PredictorSetup make_predictor_setup(const scenario::Scenario& s, wire::PredictorRole role) {
  const trajectory_update::PredictorConfig c = nodes::predictor_config(s);
  const trajectory_update::PredictorCorrectorOptions o = nodes::predictor_corrector_options(s);
  wire::PredictorSetup p;
  p.role = role;
  p.planet_rotation = c.model.planet.rotation;
  p.planet_j2 = c.model.planet.j2_on;
  p.stop_energy_jkg = c.stop_energy_jkg;
  p.step_s = c.step_s;
  p.ratio_height_m = c.ratio_height_m;
  p.attitude = c.attitude;
  p.entry_longitude_rad = c.entry_longitude_rad;
  p.entry_latitude_rad = c.entry_latitude_rad;
  p.target_longitude_rad = c.target_longitude_rad;
  p.target_latitude_rad = c.target_latitude_rad;
  p.target_altitude_m = c.target_altitude_m;
  p.max_time_s = c.max_time_s;
  p.altitude_floor_m = c.altitude_floor_m;
  const trajectory_update::PredictorStart& x = c.nominal_start;
  p.nominal_altitude_m = x.altitude_m;
  p.nominal_longitude_rad = x.longitude_rad;
  p.nominal_latitude_rad = x.latitude_rad;
  p.nominal_velocity_mps = x.velocity_mps;
  p.nominal_flight_path_rad = x.flight_path_rad;
  p.nominal_heading_rad = x.heading_rad;
  p.nominal_bank_rad = x.bank_rad;
  p.factor_gain = o.factor_gain;
  p.max_iterations = static_cast<std::uint32_t>(o.max_iterations);
  p.tolerance_km = o.tolerance_km;
  p.altitude_weight = o.altitude_weight;
  p.period_ticks = scenario::update_period_ticks(s);
  p.latency_ticks = scenario::update_latency_ticks(s);
  return p;
}

}  // namespace gnc::bridge
