// a and b of D'' = a + b u (3.30) against finite differences of the drag along the
// energy-domain equations of motion of gnc_models (2.23-2.25), integrated with RK4 at fixed
// vertical lift-over-drag u, at random states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gnc/guidance/drag_law.hpp"
#include "gnc/guidance/guidance_model.hpp"
#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/eom_energy.hpp"
#include "gnc/models/rk4.hpp"
#include "gnc/random/random_source.hpp"

namespace gnc::guidance {
namespace {

using models::StateVector;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

GuidanceModel nominal_model() {
  return GuidanceModel{models::Planet::guidance(), models::Vehicle{},
                       models::make_atmosphere(models::AtmosphereVariant::Nominal),
                       models::AeroTable::representative()};
}

// Model drag k rho v^2 C_D S/(2m) at a state.
double drag_at(const GuidanceModel& m, double k, const StateVector<double>& x) {
  const auto atm = m.atmosphere.eval(x[models::kH]);
  const auto co = m.aero.eval(x[models::kV] / atm.c);
  return k * models::aero_accelerations(atm.rho, x[models::kV], co.cd, co.cl, m.vehicle.mass,
                                        m.vehicle.area).drag;
}

// State after an energy change dE along (2.23-2.25) with lift = u D at bank 0.
StateVector<double> fly(const GuidanceModel& m, double k, double u, StateVector<double> x, double dE) {
  const auto f = [&](double, const StateVector<double>& s) {
    const double d = drag_at(m, k, s);
    return models::energy_rates_from_aero(m.planet, s, d, u * d, 0.0);
  };
  const int n = 40;
  return models::rk4_integrate(f, 0.0, x, dE / n, n);
}

struct FdDerivatives { double d1, d2; };
FdDerivatives finite_differences(const GuidanceModel& m, double k, double u,
                                 const StateVector<double>& x, double dE) {
  const double d0 = drag_at(m, k, x);
  const double dp = drag_at(m, k, fly(m, k, u, x, dE));
  const double dm = drag_at(m, k, fly(m, k, u, x, -dE));
  return {(dp - dm) / (2 * dE), (dp - 2 * d0 + dm) / (dE * dE)};
}

TEST(DragLaw, TermsMatchFiniteDifferencesAtRandomStates) {
  const GuidanceModel m = nominal_model();
  random::RandomSource rng(20170101);
  double worst_a = 0, worst_b = 0, worst_d1 = 0;
  for (int trial = 0; trial < 40; ++trial) {
    StateVector<double> x;
    x << rng.uniform(15e3, 80e3), 0.1, rng.uniform(-0.5, 0.5), rng.uniform(1200.0, 5500.0),
        rng.uniform(-18.0, 3.0) * kDeg, rng.uniform(0.0, 6.0);
    const double k = rng.uniform(0.85, 1.2);
    const ModelSample s = model_point(m, x[models::kH], x[models::kV]);
    if (k * s.drag < 0.5) {  // below the engage level of the tracker: draw again
      --trial;
      continue;
    }
    DragLawInput in;
    in.drag = k * s.drag;
    in.altitude = x[models::kH];
    in.velocity = x[models::kV];
    in.flight_path = x[models::kGamma];
    in.mu = m.planet.mu;
    in.radius = m.planet.radius;
    const DragLawTerms t = drag_law_terms(s.point, in);
    ASSERT_NEAR(in.drag, drag_at(m, k, x), 1e-12 * in.drag);

    const double u1 = -0.15, u2 = 0.15;
    // Energy step for about 3 m of altitude change (h' = -sin(gamma)/D), at least 30 J/kg
    // (round-off of the second difference at low drag). The atmosphere spline's third
    // derivative jumps at its 1 km knots, which limits the accuracy near a knot to ~1e-4.
    const double de = std::fmax(3.0 * in.drag / std::fmax(std::fabs(std::sin(in.flight_path)), 0.02), 30.0);
    const FdDerivatives f1 = finite_differences(m, k, u1, x, de);
    const FdDerivatives f2 = finite_differences(m, k, u2, x, de);
    const double b_fd = (f2.d2 - f1.d2) / (u2 - u1);
    const double a_fd = f1.d2 - b_fd * u1;
    const double scale = std::fabs(t.a) + 0.2 * std::fabs(t.b);  // |D''| over the L/D range
    const double ea = std::fabs(t.a - a_fd) / scale;
    const double eb = std::fabs(t.b - b_fd) / std::fabs(t.b);
    // D' relative to its own size plus its change over the stencil (D' may cross zero).
    const double e1 = std::fabs(t.drag_d1 - f1.d1) / (std::fabs(t.drag_d1) + scale * de);
    worst_a = std::fmax(worst_a, ea);
    worst_b = std::fmax(worst_b, eb);
    worst_d1 = std::fmax(worst_d1, e1);
    EXPECT_LT(ea, 5e-4) << "trial " << trial << " a=" << t.a << " fd=" << a_fd;
    EXPECT_LT(eb, 1e-4) << "trial " << trial << " b=" << t.b << " fd=" << b_fd;
    EXPECT_LT(e1, 1e-4) << "trial " << trial;
    // Control authority has the physical sign: more lift up lowers D'' (u is applied as E
    // decreases: the vehicle rises and drag falls behind).
    EXPECT_LT(t.b, 0.0);
  }
  std::printf("worst relative errors: a %.2e, b %.2e, D' %.2e\n", worst_a, worst_b, worst_d1);
  RecordProperty("worst_relative_error_a", std::to_string(worst_a));
  RecordProperty("worst_relative_error_b", std::to_string(worst_b));
  RecordProperty("worst_relative_error_d1", std::to_string(worst_d1));
}

TEST(DragLaw, DragCoefficientCurvatureFromAdMatchesFiniteDifference) {
  const GuidanceModel m = nominal_model();
  for (double mach : {1.7, 2.6, 4.1, 9.3, 17.0}) {
    const double v = 300.0 * mach;
    // Altitude where c is about 300 m/s is irrelevant: Mach is what the sample uses.
    const ModelSample s = model_point(m, 30e3, v);
    const double h = 1e-4;
    const double dp = m.aero.eval(s.mach + h).dcd_dm, dm = m.aero.eval(s.mach - h).dcd_dm;
    EXPECT_NEAR(s.point.cd_mm, (dp - dm) / (2 * h), 1e-6 * (1 + std::fabs(s.point.cd_mm)));
  }
}

TEST(ModelPoint, AltitudeWindowIsExactForExponentialDensityAndQuadraticSoundSpeed) {
  // ln(rho) linear and c quadratic in h: the table splines reproduce them, and so do the
  // central differences of the window, at any window width.
  std::vector<double> h, rho, c;
  const double H = 11.1e3;
  for (double x = 0; x <= 130e3; x += 1e3) {
    h.push_back(x);
    rho.push_back(0.02 * std::exp(-x / H));
    c.push_back(240.0 - 1e-3 * x + 4e-9 * x * x);
  }
  GuidanceModel m = nominal_model();
  ASSERT_TRUE(m.atmosphere.fit(h, rho, c));
  for (double w : {0.0, 2000.0, 5000.0}) {
    for (double x : {23.4e3, 50.0e3, 71.7e3}) {
      const ModelSample s = model_point(m, x, 3000.0, w);
      const double r = 0.02 * std::exp(-x / H);
      EXPECT_NEAR(s.point.rho_h, -r / H, 1e-9 * r / H) << "w " << w << " h " << x;
      EXPECT_NEAR(s.point.rho_hh, r / (H * H), 1e-7 * r / (H * H)) << "w " << w << " h " << x;
      EXPECT_NEAR(s.point.c_h, -1e-3 + 8e-9 * x, 1e-10);
      EXPECT_NEAR(s.point.c_hh, 8e-9, 1e-12);
    }
  }
}

}  // namespace
}  // namespace gnc::guidance
