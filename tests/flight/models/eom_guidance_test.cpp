// The guidance EOM (eom_guidance.hpp) against the general time-domain EOM (eom_time.hpp) on the
// guidance planet without wind: the same equations in another form, equal to rounding; and the
// density and D, L against the atmosphere table and (2.2) directly. On the rotating planet (with
// and without J2): against the simulation's EOM (built in NED, as the truth and the oracle fly it)
// at random states and integrated side by side, and against the Jacobi integral of the rotating
// frame, C = v^2/2 - U(r, phi) - Omega^2 (r cos phi)^2 / 2 with U the central + J2 potential
// (gravity.hpp), whose rate is the work of the drag alone, dC/dt = -v D (lift, Coriolis: none).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "gnc/models/eom_guidance.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/rk4.hpp"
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

namespace {

// The rotating planets of the catalog's planet option (entry/planet_model.hpp).
const gm::Planet kRotatingPlanets[] = {gm::Planet::rotating_central(), gm::Planet::simulation()};

}  // namespace

TEST(GuidanceEom, EqualsTheSimulationEomOnTheRotatingPlanet) {
  for (const gm::Planet& p : kRotatingPlanets) {
    const auto m = gm::test::nominal_model(p);
    std::mt19937_64 g(12);
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const gm::StateVector<double> x = gm::test::random_state(g);
      const double sigma = gm::test::uniform(g, -3.1, 3.1);
      const gm::StateVector<double> ref = gm::time_rates(m, x, sigma);  // NED force, no wind
      const gm::StateVector<double> dx = gm::guidance_rates(m, x, sigma).dx;
      const gm::GuidanceAero<double> a = gm::guidance_aero(m, x[gm::kH], x[gm::kV]);
      const double rr = p.radius + x[gm::kH], v = x[gm::kV], w = p.rate();
      const double terms = a.drag + a.lift + p.mu / (rr * rr) + v * v / rr / std::cos(x[gm::kLat]) + 2.0 * w * v +
                           w * w * rr;
      for (int j = 0; j < 6; ++j) {
        const double scale = j < gm::kV ? std::fabs(ref[j]) + 1e-300 : terms / (j == gm::kV ? 1.0 : v * std::cos(x[gm::kGamma]));
        const double e = std::fabs(dx[j] - ref[j]) / scale;
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-13) << "component " << j << " at state " << k << " j2 " << p.j2_on;
      }
    }
    std::printf("j2 %d: max relative difference %.2e\n", p.j2_on, worst);
  }
}

// From the entry interface of Table 6.1 at constant bank 50 deg for 200 s (RK4, 0.1 s): the
// guidance model on the rotating planet with J2 ends where the simulation's EOM ends (to 1 m),
// and 0.1 s RK4 is converged there (0.05 s moves the end by less than 1 m); the non-rotating
// model ends kilometres away.
TEST(GuidanceEom, RotatingModelFliesWithTheSimulationEom) {
  const auto sim = gm::test::nominal_model(gm::Planet::simulation());
  const auto flat = gm::test::nominal_model(gm::Planet::guidance());
  gm::StateVector<double> x0;
  x0 << 120e3, 0.0, 0.0, 5440.8, -13.6 * gm::kDegToRad, 90.0 * gm::kDegToRad;
  const double sigma = 50.0 * gm::kDegToRad;
  auto fly = [&](auto f, double dt) {
    gm::StateVector<double> x = x0;
    const int n = static_cast<int>(std::lround(200.0 / dt));
    for (int i = 0; i < n; ++i) x = gm::rk4_step(f, i * dt, x, dt);
    return x;
  };
  const auto planned = [&](double, const gm::StateVector<double>& x) { return gm::guidance_rates(sim, x, sigma).dx; };
  const auto truth = [&](double, const gm::StateVector<double>& x) { return gm::time_rates(sim, x, sigma); };
  const auto thesis = [&](double, const gm::StateVector<double>& x) { return gm::guidance_rates(flat, x, sigma).dx; };
  const gm::StateVector<double> a = fly(planned, 0.1), b = fly(truth, 0.1), c = fly(planned, 0.05), d = fly(thesis, 0.1);
  auto distance_m = [](const gm::StateVector<double>& p, const gm::StateVector<double>& q) {
    const double r = gm::kMarsRadius;
    const double horizontal = r * std::hypot((p[gm::kLon] - q[gm::kLon]) * std::cos(p[gm::kLat]), p[gm::kLat] - q[gm::kLat]);
    return std::hypot(horizontal, p[gm::kH] - q[gm::kH]);
  };
  EXPECT_LT(distance_m(a, b), 1.0);
  EXPECT_LT(distance_m(a, c), 1.0);
  EXPECT_LT(std::fabs(a[gm::kV] - b[gm::kV]), 1e-3);
  EXPECT_GT(distance_m(a, d), 1000.0);
  EXPECT_LT(a[gm::kV], 1000.0);  // the flight got deep into the atmosphere (sanity of the set-up)
  std::printf("rotating J2 vs simulation %.3g m, vs non-rotating %.3g km\n", distance_m(a, b), distance_m(a, d) / 1e3);
}

TEST(GuidanceEom, JacobiIntegralOfTheRotatingFrameChangesByTheDragWorkOnly) {
  for (const gm::Planet& p : kRotatingPlanets) {
    const auto m = gm::test::nominal_model(p);
    std::mt19937_64 g(13);
    for (int k = 0; k < 500; ++k) {
      const gm::StateVector<double> x = gm::test::random_state(g);
      const double sigma = gm::test::uniform(g, -3.1, 3.1);
      const gm::GuidanceRates<double> r = gm::guidance_rates(m, x, sigma);
      const gm::StateVector<double>& dx = r.dx;
      const double rr = p.radius + x[gm::kH], v = x[gm::kV], phi = x[gm::kLat], w = p.rate();
      const double j2 = p.j2_coefficient(), R = p.radius, s = std::sin(phi), c = std::cos(phi);
      // U = mu/r (1 - J2 (R/r)^2 (3 s^2 - 1)/2): dU/dr and dU/dphi written out here.
      const double dU_dr = -p.mu / (rr * rr) * (1.0 - 1.5 * j2 * (R / rr) * (R / rr) * (3.0 * s * s - 1.0));
      const double dU_dphi = -p.mu / rr * j2 * (R / rr) * (R / rr) * 3.0 * s * c;
      const double dC = v * dx[gm::kV] - dU_dr * dx[gm::kH] - dU_dphi * dx[gm::kLat] -
                        w * w * (rr * c * c * dx[gm::kH] - rr * rr * c * s * dx[gm::kLat]);
      const double scale = v * (r.drag + r.lift + p.mu / (rr * rr) + 2.0 * w * v + w * w * rr);
      EXPECT_NEAR(dC, -v * r.drag, 1e-13 * scale) << "state " << k << " j2 " << p.j2_on;
    }
  }
}
