// The guidance EOM (eom_guidance.hpp) against the general time-domain EOM (eom_time.hpp) on the
// guidance planet without wind: the same equations in another form, equal to rounding; and the
// density and D, L against the atmosphere table and (2.2) directly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "gnc/models/eom_guidance.hpp"
#include "gnc/models/eom_time.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;

TEST(GuidanceEom, EqualsTheGeneralEomOnTheGuidancePlanet) {
  const auto m = gm::test::nominal_model(gm::Planet::guidance());
  std::mt19937_64 g(11);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const gm::StateVector<double> x = gm::test::random_state(g);
    const double sigma = gm::test::uniform(g, -3.1, 3.1);
    const gm::StateVector<double> ref = gm::time_rates(m, x, sigma);
    const gm::GuidanceRates<double> r = gm::guidance_rates(m, x, sigma);
    // Relative to the terms of each sum (gravity, centrifugal, aero), which may cancel.
    const gm::GuidanceAero<double> a = gm::guidance_aero(m, x[gm::kH], x[gm::kV]);
    const double rr = m.planet.radius + x[gm::kH], v = x[gm::kV];
    const double terms = a.drag + a.lift + m.planet.mu / (rr * rr) + v * v / rr / std::cos(x[gm::kLat]);
    for (int j = 0; j < 6; ++j) {
      const double scale = j < gm::kV ? std::fabs(ref[j]) + 1e-300 : terms / (j == gm::kV ? 1.0 : v * std::cos(x[gm::kGamma]));
      const double e = std::fabs(r.dx[j] - ref[j]) / scale;
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-13) << "component " << j << " at state " << k;
    }
  }
  EXPECT_LT(worst, 1e-13);
  std::printf("max relative difference %.2e\n", worst);
}

TEST(GuidanceEom, DensityAndAccelerationsFromTheTables) {
  const auto m = gm::test::nominal_model(gm::Planet::guidance());
  const double h = 42e3, v = 3800.0;
  const gm::GuidanceAero<double> a = gm::guidance_aero(m, h, v);
  const auto atm = m.atmosphere.eval(h);
  const auto co = m.aero.eval(v / atm.c);
  const double q = 0.5 * atm.rho * v * v;  // (2.1)
  EXPECT_EQ(a.rho, atm.rho);
  EXPECT_NEAR(a.drag, q * m.vehicle.area * co.cd / m.vehicle.mass, 1e-12 * a.drag);  // (2.2a)
  EXPECT_NEAR(a.lift, q * m.vehicle.area * co.cl / m.vehicle.mass, 1e-12 * a.lift);  // (2.2b)
  gm::StateVector<double> x;
  x << h, 0.1, 0.2, v, -0.1, 1.0;
  EXPECT_EQ(gm::guidance_rates(m, x, 0.3).rho, atm.rho);
}
