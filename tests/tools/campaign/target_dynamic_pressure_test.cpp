// The target state's dynamic pressure under a case's atmosphere and wind, against 0.5 rho v^2
// computed here from the nominal table and the approach course.
#include "gnc/campaign/target_dynamic_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/campaign/runner.hpp"
#include "gnc/models/atmosphere_model.hpp"

namespace gc = gnc::campaign;

namespace {

double nominal_q(double v) {
  const double rho = gnc::models::make_atmosphere(gnc::models::AtmosphereVariant::Nominal).density(10000.0);
  return 0.5 * rho * v * v;
}

TEST(TargetDynamicPressure, CalmNominalIsHalfRhoVSquared) {
  gnc::scenario::Scenario s;  // target 10 km, 430 m/s
  EXPECT_NEAR(gc::target_dynamic_pressure_pa(s), nominal_q(430.0), 1e-9);
  EXPECT_NEAR(nominal_q(430.0), 534.6, 0.5);  // the 3 % margin below 550 Pa (docs/montecarlo.md)
}

TEST(TargetDynamicPressure, HeadWindAndDensitySineAtTheTarget) {
  gnc::scenario::Scenario s;
  const double course_deg = gc::approach_course_rad(s) * 180.0 / 3.14159265358979323846;
  s.wind.model = gnc::scenario::WindModel::Constant;  // 20 m/s against the approach course
  s.wind.north_mps = -20.0 * std::cos(course_deg * 3.14159265358979323846 / 180.0);
  s.wind.east_mps = -20.0 * std::sin(course_deg * 3.14159265358979323846 / 180.0);
  EXPECT_NEAR(gc::target_dynamic_pressure_pa(s), nominal_q(450.0), 1e-6);
  // Density sine at its crest on the target altitude: x1.08.
  s.atmosphere.density_sine.amplitude_entry = 0.3;
  s.atmosphere.density_sine.amplitude_chute = 0.08;
  s.atmosphere.density_sine.wavelength_m = 40000.0;
  s.atmosphere.density_sine.phase_deg = 0.0;  // 2 pi 10 / 40 = 90 deg
  EXPECT_NEAR(gc::target_dynamic_pressure_pa(s), 1.08 * nominal_q(450.0), 1e-6);
}

}  // namespace
