#include "gnc/campaign/target_dynamic_pressure.hpp"

#include <cmath>

#include "gnc/campaign/runner.hpp"
#include "gnc/sim/environment_simulation.hpp"

namespace gnc::campaign {

double target_dynamic_pressure_pa(const scenario::Scenario& s) {
  const double h = s.target.altitude_m;
  const double rho = sim::make_truth_model(s).atmosphere.density(h);
  const models::Vector3<double> w = sim::make_wind(s).at(h);
  const double course = approach_course_rad(s);
  const double north = s.target.velocity_mps * std::cos(course) - w[0];  // air velocity (2.3)
  const double east = s.target.velocity_mps * std::sin(course) - w[1];
  return 0.5 * rho * (north * north + east * east);
}

}  // namespace gnc::campaign
