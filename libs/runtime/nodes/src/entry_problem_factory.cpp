#include "gnc/nodes/entry_problem_factory.hpp"

#include "gnc/models/constants.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"

namespace gnc::nodes {

models::Planet catalog_planet(const scenario::Scenario& s) {
  models::Planet p = models::Planet::guidance();  // Table 2.2 constants, J2 of the simulation
  p.rotation = s.guidance.trajectory_update.catalog_planet != scenario::CatalogPlanet::NonRotating;
  p.j2_on = s.guidance.trajectory_update.catalog_planet == scenario::CatalogPlanet::RotatingJ2;
  return p;
}

entry::TimeProblem make_entry_problem(const scenario::Scenario& s) {
  entry::ProblemConfig c;
  c.target_velocity = s.target.velocity_mps;  // v_target of (6.16a)
  guidance::GuidanceModel m = make_guidance_model(s);
  m.planet = catalog_planet(s);
  return entry::TimeProblem(m, c);
}

entry::TerminalTarget entry_target(const scenario::Scenario& s) {
  entry::TerminalTarget t;
  t.h = s.target.altitude_m;
  t.lon = s.target.longitude_deg * models::kDegToRad;
  t.lat = s.target.latitude_deg * models::kDegToRad;
  return t;
}

Eigen::VectorXd nominal_entry_parameters(const scenario::Scenario& s) {
  constexpr double d = models::kDegToRad;
  models::EntryState e;  // the unperturbed entry interface: the guidance plans for the nominal
  e.h = s.entry.altitude_m;
  e.lon = s.entry.longitude_deg * d;
  e.lat = s.entry.latitude_deg * d;
  e.v = s.entry.velocity_mps;
  e.gamma = s.entry.flight_path_deg * d;
  e.chi = s.entry.heading_deg * d;
  return entry::nominal_parameters(e, entry_target(s));
}

trajectory_update::OnlineUpdateOptions online_update_options(const scenario::Scenario& s) {
  const scenario::SensitivityUpdate& k = s.guidance.trajectory_update.sensitivity;
  trajectory_update::OnlineUpdateOptions o;
  o.keep_reference_crossrange = k.keep_reference_crossrange;
  o.activate_bounds = k.activate_bounds;
  o.partial_steps = k.partial_steps;
  return o;
}

}  // namespace gnc::nodes
