// The entry problem's right-hand side as the transcription evaluates it: dynamics_lagrange
// (one call, shared density and cos(sigma)) gives exactly dynamics + lagrange, in double and with
// the AD scalars (values, gradients, Hessians); dynamics and path constraints agree to rounding
// with the general libs/flight/models EOM and aero_state on the perturbed model (6.16b, 6.16e-g).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gnc/entry/time_problem.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/path_constraints.hpp"
#include "gnc/ocp/models_scalar.hpp"
#include "gnc/sensitivity/rk4.hpp"

namespace ge = gnc::entry;
namespace gm = gnc::models;
using gnc::ocp::ad::Dual2;

namespace {

const ge::TimeProblem& problem() {
  static const ge::TimeProblem pb(
      gm::make_entry_model(gm::Planet::guidance(), gm::Vehicle{}, gm::make_atmosphere(gm::AtmosphereVariant::Nominal),
                           gm::AeroTable::representative()),
      ge::ProblemConfig{});
  return pb;
}

double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * (static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0));
}

struct Point {
  double x[ge::kNumStates], u[1], p[ge::kNumParams];
};

Point random_point(std::mt19937_64& g) {
  Point s;
  const double lo[7] = {12e3, -1.0, -1.0, 500.0, -0.35, -3.0, -3.0};
  const double hi[7] = {125e3, 1.0, 1.0, 5800.0, 0.05, 3.0, 3.0};
  for (int j = 0; j < 7; ++j) s.x[j] = uniform(g, lo[j], hi[j]);
  s.u[0] = uniform(g, -0.2, 0.2);
  for (int j = 0; j < ge::kNumParams; ++j) s.p[j] = 0.0;
  s.p[ge::kDL] = uniform(g, -0.2, 0.2);
  s.p[ge::kDD] = uniform(g, -0.2, 0.2);
  s.p[ge::kDM] = uniform(g, -30.0, 30.0);
  return s;
}

}  // namespace

TEST(EntryRates, CombinedCallEqualsDynamicsPlusLagrangeBitwise) {
  static_assert(gnc::sensitivity::HasDynamicsLagrange<ge::TimeProblem, double>::value);
  static_assert(gnc::sensitivity::HasDynamicsLagrange<ge::TimeProblem, Dual2>::value);
  std::mt19937_64 g(5);
  for (int k = 0; k < 500; ++k) {
    const Point s = random_point(g);
    double f[7], fc[7];
    problem().dynamics(s.x, s.u, s.p, f);
    const double l = problem().lagrange(s.x, s.u, s.p);
    const double lc = problem().dynamics_lagrange(s.x, s.u, s.p, fc);
    EXPECT_EQ(l, lc);
    for (int j = 0; j < 7; ++j) EXPECT_EQ(f[j], fc[j]) << j;
  }
}

TEST(EntryRates, CombinedCallEqualsDynamicsPlusLagrangeWithAd) {
  std::mt19937_64 g(6);
  const Point s = random_point(g);
  const int n = 7 + 1 + 3;  // x, u, (dL, dD, dm)
  Dual2 x[7], u[1], p[ge::kNumParams];
  for (int j = 0; j < 7; ++j) x[j] = Dual2::variable(s.x[j], j, n);
  u[0] = Dual2::variable(s.u[0], 7, n);
  for (int j = 0; j < ge::kNumParams; ++j) p[j] = Dual2(s.p[j]);
  p[ge::kDL] = Dual2::variable(s.p[ge::kDL], 8, n);
  p[ge::kDD] = Dual2::variable(s.p[ge::kDD], 9, n);
  p[ge::kDM] = Dual2::variable(s.p[ge::kDM], 10, n);
  Dual2 f[7], fc[7];
  problem().dynamics(x, u, p, f);
  const Dual2 l = problem().lagrange(x, u, p);
  const Dual2 lc = problem().dynamics_lagrange(x, u, p, fc);
  EXPECT_EQ(l.v, lc.v);
  EXPECT_EQ((l.g - lc.g).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((l.H - lc.H).cwiseAbs().maxCoeff(), 0.0);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(f[j].v, fc[j].v);
    EXPECT_EQ((f[j].g - fc[j].g).cwiseAbs().maxCoeff(), 0.0) << j;
    EXPECT_EQ((f[j].H - fc[j].H).cwiseAbs().maxCoeff(), 0.0) << j;
  }
}

// The reference: the general EOM (NED aerodynamic acceleration, projected) on the perturbed model.
TEST(EntryRates, DynamicsAndPathAgreeWithTheGeneralModels) {
  std::mt19937_64 g(7);
  const gm::Vector3<double> calm = gm::Vector3<double>::Zero();
  for (int k = 0; k < 500; ++k) {
    const Point s = random_point(g);
    const auto m = ge::perturbed_model(problem().model(), s.p[ge::kDL], s.p[ge::kDD], s.p[ge::kDM]);
    gm::StateVector<double> xs;
    for (int j = 0; j < 6; ++j) xs[j] = s.x[j];
    const gm::StateVector<double> ref = gm::time_rates(m, xs, s.x[ge::kXSigma]);
    double f[7];
    problem().dynamics(s.x, s.u, s.p, f);
    const double v = s.x[ge::kXV], r = m.planet.radius + s.x[ge::kXH];
    const gm::AeroState<double> a = gm::aero_state(m, xs, calm);
    const double terms = a.drag + a.lift + m.planet.mu / (r * r) + v * v / r / std::cos(s.x[ge::kXLat]);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(f[j], ref[j], 1e-14 * std::fabs(ref[j])) << j;
    EXPECT_NEAR(f[ge::kXV], ref[gm::kV], 1e-14 * terms);
    EXPECT_NEAR(f[ge::kXGamma], ref[gm::kGamma], 1e-14 * terms / v);
    EXPECT_NEAR(f[ge::kXChi], ref[gm::kChi], 1e-14 * terms / (v * std::cos(s.x[ge::kXGamma])));
    EXPECT_EQ(f[ge::kXSigma], s.u[0]);
    double c[3];
    problem().path(s.x, s.u, s.p, c);
    const ge::PathLimits& lim = problem().config().limits;
    const double q = gm::heat_flux(a.rho, v, m.vehicle.nose_radius) / lim.heat_flux - 1.0;  // (6.16e)
    const double d = gm::dynamic_pressure(a.rho, v) / lim.dynamic_pressure - 1.0;
    const double n = gm::load_factor(a.drag, a.lift) / lim.load_factor - 1.0;
    EXPECT_NEAR(c[ge::kHeatFlux], q, 1e-14 * (std::fabs(q) + 1.0));
    EXPECT_NEAR(c[ge::kDynamicPressure], d, 1e-14 * (std::fabs(d) + 1.0));
    EXPECT_NEAR(c[ge::kLoadFactor], n, 1e-14 * (std::fabs(n) + 1.0));
  }
}
