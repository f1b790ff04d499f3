// The scenario's attitude loop, entry state and planet (environment_simulation.hpp), apart from the
// integrator: the on-board configuration factories (nodes::predictor_config) use them without
// linking CVODE into the executables that do not integrate the truth.
#include "gnc/sim/environment_simulation.hpp"

#include "gnc/models/constants.hpp"

namespace gnc::sim {

namespace {
constexpr double kDeg = models::kDegToRad;
}  // namespace

models::Planet scenario_planet(const scenario::Scenario& s) {
  models::Planet planet = models::Planet::simulation();
  planet.rotation = s.planet.rotation;
  planet.j2_on = s.planet.j2;
  return planet;
}

guidance::AttitudeLoopConfig make_attitude_config(const scenario::Attitude& a) {
  guidance::AttitudeLoopConfig c;
  c.kp = a.kp;
  c.ki = a.ki;
  c.kd = a.kd;
  c.max_rate = a.max_rate_deg_s * kDeg;
  c.max_accel = a.max_accel_deg_s2 * kDeg;
  c.through_lift_up = a.reversal == scenario::ReversalPath::LiftUp;
  return c;
}

models::StateVector<double> entry_state(const scenario::Scenario& s) {
  models::StateVector<double> x;
  const scenario::Entry& e = s.entry;
  const scenario::Perturbations& p = s.perturbations;
  x << e.altitude_m + p.altitude_m, (e.longitude_deg + p.longitude_deg) * kDeg,
      (e.latitude_deg + p.latitude_deg) * kDeg, e.velocity_mps + p.velocity_mps,
      (e.flight_path_deg + p.flight_path_deg) * kDeg, (e.heading_deg + p.heading_deg) * kDeg;
  return x;
}

}  // namespace gnc::sim
