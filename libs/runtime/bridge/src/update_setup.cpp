#include "gnc/bridge/update_setup.hpp"

#include <filesystem>
#include <stdexcept>

#include "gnc/nodes/entry_problem_factory.hpp"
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

}  // namespace gnc::bridge
