// Problem 6.15: the dynamics against (6.16b)-(6.16g) written out independently, AD derivatives
// of every problem function against central differences, the parameter mappings.
#include <gtest/gtest.h>

#include <cmath>

#include "entry_model_fixture.hpp"
#include "gnc/entry/energy_problem.hpp"
#include "gnc/entry/parameters.hpp"
#include "gnc/ocp/models_scalar.hpp"

namespace ge = gnc::entry;
namespace gm = gnc::models;
using gnc::ocp::ad::Dual1;

namespace {

constexpr int kNy = 7 + 1 + ge::kNumParams;  // x, u, p

Eigen::VectorXd sample_point() {
  Eigen::VectorXd y(kNy);
  y << 42e3, 0.05, 0.42, 3900.0, -0.11, 1.7, 0.9,  // x
      0.02 * 0.0174533,                            // u = sigma_dot [rad/s]
      0.07, -0.05, 30.0, 120e3, 0.0, 0.436, 5440.8, -0.253, 1.70, 10e3, 0.197, 0.407;  // p
  return y;
}

// (6.16b) with (6.16f, 6.16g), written out from the thesis, non-rotating planet.
Eigen::VectorXd thesis_rates(const Eigen::VectorXd& y) {
  const ge::Model& m = entry_test::model();
  const double h = y[0], phi = y[2], v = y[3], g = y[4], chi = y[5], sigma = y[6];
  const double dL = y[8 + ge::kDL], dD = y[8 + ge::kDD], dm = y[8 + ge::kDM];
  const double r = gm::kMarsRadius + h, grav = gm::kMarsMu / (r * r);
  const auto atm = m.atmosphere.eval(h);
  const auto co = m.aero.eval(v / atm.c);
  const double qs = 0.5 * atm.rho * v * v * m.vehicle.area / m.vehicle.mass;
  const double k = 1050.0 / (1050.0 + dm);
  const double L = qs * co.cl * (1 + dL) * k, D = qs * co.cd * (1 + dD) * k;
  Eigen::VectorXd f(7);
  f << v * std::sin(g), v * std::cos(g) * std::sin(chi) / (r * std::cos(phi)), v * std::cos(g) * std::cos(chi) / r,
      -D - grav * std::sin(g), L / v * std::cos(sigma) + (v / r - grav / v) * std::cos(g),
      L * std::sin(sigma) / (v * std::cos(g)) + v / r * std::cos(g) * std::sin(chi) * std::tan(phi), y[7];
  return f;
}

// All problem functions stacked: dynamics (7), lagrange, mayer, initial (6), final (3), path (3).
template <class T>
std::vector<T> all_functions(const ge::TimeProblem& pb, const std::vector<T>& y) {
  const T* x = y.data();
  const T* u = x + 7;
  const T* p = x + 8;
  std::vector<T> out(7 + 1 + 1 + 6 + 3 + 3);
  pb.dynamics(x, u, p, &out[0]);
  out[7] = pb.lagrange(x, u, p);
  out[8] = pb.mayer(x, T(200.0), p);
  pb.initial(x, p, &out[9]);
  pb.final(x, p, &out[15]);
  pb.path(x, u, p, &out[18]);
  return out;
}

}  // namespace

TEST(EntryTimeProblem, DynamicsMatchThesisEquations) {
  const ge::TimeProblem pb = entry_test::time_problem();
  const Eigen::VectorXd y = sample_point();
  double f[7];
  pb.dynamics(y.data(), y.data() + 7, y.data() + 8, f);
  const Eigen::VectorXd ref = thesis_rates(y);
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(f[j], ref[j], 1e-11 * (1 + std::fabs(ref[j]))) << "state " << j;
}

TEST(EntryTimeProblem, DynamicsMatchModelsEomAtNominalParameters) {
  const ge::TimeProblem pb = entry_test::time_problem();
  Eigen::VectorXd y = sample_point();
  y.segment(8, 3).setZero();
  double f[7];
  pb.dynamics(y.data(), y.data() + 7, y.data() + 8, f);
  gm::StateVector<double> s = y.head<6>();
  const gm::StateVector<double> r = gm::time_rates(entry_test::model(), s, y[6]);
  // The problem uses the guidance EOM (models/eom_guidance.hpp: trajectory axes, no NED
  // vectors), the same equations as time_rates on the non-rotating planet to rounding.
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(f[j], r[j], 1e-14 * (1 + std::fabs(r[j]))) << "state " << j;
  EXPECT_EQ(f[6], y[7]);
}

TEST(EntryTimeProblem, PathConstraintsAreNormalisedTable62) {
  const ge::TimeProblem pb = entry_test::time_problem();
  const Eigen::VectorXd y = sample_point();
  double c[3];
  pb.path(y.data(), y.data() + 7, y.data() + 8, c);
  const auto atm = entry_test::model().atmosphere.eval(y[0]);
  const double v = y[3];
  EXPECT_NEAR(c[0], gm::kSuttonGravesMars * std::sqrt(atm.rho / 0.7) * v * v * v / 1.6e6 - 1, 1e-12);
  EXPECT_NEAR(c[1], 0.5 * atm.rho * v * v / 17e3 - 1, 1e-12);
  const Eigen::VectorXd f = thesis_rates(y);
  // load factor from D and L of (6.16f, g): D = -(v_dot + g sin gamma)
  const double r = gm::kMarsRadius + y[0];
  const double D = -(f[3] + gm::kMarsMu / (r * r) * std::sin(y[4]));
  const double ld = entry_test::model().aero.eval(v / atm.c).cl / entry_test::model().aero.eval(v / atm.c).cd *
                    (1 + y[8]) / (1 + y[9]);
  EXPECT_NEAR(c[2], D * std::sqrt(1 + ld * ld) / gm::kEarthGravity / 15 - 1, 1e-10);
}

TEST(EntryTimeProblem, AdDerivativesMatchCentralDifferences) {
  const ge::TimeProblem pb = entry_test::time_problem();
  const Eigen::VectorXd y0 = sample_point();
  std::vector<Dual1> yd(kNy);
  for (int i = 0; i < kNy; ++i) yd[i] = Dual1::variable(y0[i], i, kNy);
  const std::vector<Dual1> fd = all_functions(pb, yd);
  for (int c = 0; c < kNy; ++c) {
    const double step = 1e-6 * std::max(1.0, std::fabs(y0[c]));
    std::vector<double> yp(y0.data(), y0.data() + kNy), ym = yp;
    yp[c] += step;
    ym[c] -= step;
    const std::vector<double> fp = all_functions(pb, yp), fm = all_functions(pb, ym);
    for (size_t r = 0; r < fd.size(); ++r) {
      const double num = (fp[r] - fm[r]) / (2 * step);
      const double ad = fd[r].constant() ? 0.0 : fd[r].g[c];
      EXPECT_NEAR(ad, num, 1e-6 * (std::fabs(num) + std::fabs(fd[r].v) / std::max(1.0, std::fabs(y0[c])) + 1e-6))
          << "function " << r << " variable " << c;
    }
  }
}

TEST(EntryParameters, NominalAndFromEstimate) {
  const Eigen::VectorXd p0 = ge::nominal_parameters(gm::EntryState{}, ge::TerminalTarget{});
  EXPECT_EQ(p0.size(), ge::kNumParams);
  EXPECT_EQ(p0[ge::kHs], 120000.0);
  EXPECT_NEAR(p0[ge::kChis], 97.4 * gm::kDegToRad, 1e-15);
  EXPECT_NEAR(p0[ge::kLonf], 11.3 * gm::kDegToRad, 1e-15);
  EXPECT_STREQ(ge::parameter_name(ge::kGammas), "gamma_s");
  EXPECT_STREQ(ge::parameter_unit(ge::kDM), "kg");
  gnc::msg::NavEstimate n;
  n.altitude_m = 50e3;
  n.velocity_mps = 3000;
  n.flight_path_rad = -0.1;
  n.lift_factor = 1.1;
  n.drag_factor = 0.95;
  n.mass_factor = 1.02;
  const Eigen::VectorXd p = ge::parameters_from_estimate(n, ge::TerminalTarget{}, 1050.0);
  EXPECT_NEAR(p[ge::kDL], 1.1 / 1.02 - 1.0, 1e-15);  // the mass factor folded in, dm = 0
  EXPECT_NEAR(p[ge::kDD], 0.95 / 1.02 - 1.0, 1e-15);
  EXPECT_EQ(p[ge::kDM], 0.0);
  EXPECT_EQ(p[ge::kHs], 50e3);
  EXPECT_EQ(p[ge::kGammas], -0.1);
  EXPECT_EQ(p[ge::kHf], 10e3);
  // The mass factor enters like the thesis's 1050/(1050 + dm): kL/km of parameter_ekf.hpp.
  EXPECT_NEAR((1 + p[ge::kDL]) * 1050 / (1050 + p[ge::kDM]), 1.1 / 1.02, 1e-15);
}

// The folded parameters give the same problem: dynamics, path constraints and objective at
// (kL/km - 1, kD/km - 1, 0) equal those at (kL - 1, kD - 1, (km - 1) m0), (6.16f, 6.16g).
TEST(EntryParameters, FoldedMassFactorIsTheSameProblem) {
  const ge::TimeProblem tp = entry_test::time_problem();
  const double m0 = tp.model().vehicle.mass;
  Eigen::VectorXd y = sample_point();
  double* x = y.data();
  double* u = y.data() + 7;
  Eigen::VectorXd with_mass(ge::kNumParams);
  with_mass << 0.15 - 1.0, 0.14 - 1.0, (0.145 - 1.0) * m0, 0, 0, 0, 0, 0, 0, 0, 0, 0;  // a drifted EKF
  gnc::msg::NavEstimate n;
  n.lift_factor = 0.15;
  n.drag_factor = 0.14;
  n.mass_factor = 0.145;
  Eigen::VectorXd folded = ge::parameters_from_estimate(n, ge::TerminalTarget{}, m0);
  double f1[7], f2[7], c1[3], c2[3];
  tp.dynamics(x, u, with_mass.data(), f1);
  tp.dynamics(x, u, folded.data(), f2);
  tp.path(x, u, with_mass.data(), c1);
  tp.path(x, u, folded.data(), c2);
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(f1[j], f2[j], 1e-13 * (1.0 + std::fabs(f1[j]))) << j;
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(c1[j], c2[j], 1e-13 * (1.0 + std::fabs(c1[j]))) << j;
}

// Problem 6.21: x'(E) = f_time / E_dot with E_dot = -v D (2.21): the energy-domain rates times
// the time-domain ones' inverse relation, checked against the time problem, and AD vs FD.
TEST(EntryEnergyProblem, RatesAreTimeRatesOverEnergyRate) {
  const ge::TimeProblem tp = entry_test::time_problem();
  const ge::EnergyProblem ep(entry_test::model(), ge::ProblemConfig{});
  const Eigen::VectorXd y = sample_point();
  double ft[7], fe[7];
  tp.dynamics(y.data(), y.data() + 7, y.data() + 8, ft);
  ep.dynamics(y.data(), y.data() + 7, y.data() + 8, fe);
  const Eigen::VectorXd ref = thesis_rates(y);
  const double r = gm::kMarsRadius + y[0];
  const double D = -(ref[3] + gm::kMarsMu / (r * r) * std::sin(y[4]));
  const double edot = -y[3] * D;  // (2.21)
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(fe[j], ft[j] / edot, 1e-9 * std::fabs(ft[j] / edot) + 1e-15) << "state " << j;
  EXPECT_NEAR(ep.lagrange(y.data(), y.data() + 7, y.data() + 8), tp.lagrange(y.data(), y.data() + 7, y.data() + 8) / edot,
              1e-12);
}

TEST(EntryEnergyProblem, AdDerivativesMatchCentralDifferences) {
  const ge::EnergyProblem ep(entry_test::model(), ge::ProblemConfig{});
  const Eigen::VectorXd y0 = sample_point();
  auto eval = [&](const auto& y) {
    using T = std::decay_t<decltype(y[0])>;
    std::vector<T> out(8);
    ep.dynamics(y.data(), y.data() + 7, y.data() + 8, out.data());
    out[7] = ep.lagrange(y.data(), y.data() + 7, y.data() + 8);
    return out;
  };
  std::vector<Dual1> yd(kNy);
  for (int i = 0; i < kNy; ++i) yd[i] = Dual1::variable(y0[i], i, kNy);
  const std::vector<Dual1> fd = eval(yd);
  for (int c = 0; c < kNy; ++c) {
    const double step = 1e-6 * std::max(1.0, std::fabs(y0[c]));
    std::vector<double> yp(y0.data(), y0.data() + kNy), ym = yp;
    yp[c] += step;
    ym[c] -= step;
    const std::vector<double> fp = eval(yp), fm = eval(ym);
    for (size_t r = 0; r < fd.size(); ++r) {
      const double num = (fp[r] - fm[r]) / (2 * step);
      const double ad = fd[r].constant() ? 0.0 : fd[r].g[c];
      EXPECT_NEAR(ad, num, 1e-6 * (std::fabs(num) + std::fabs(fd[r].v) / std::max(1.0, std::fabs(y0[c])) + 1e-12))
          << "function " << r << " variable " << c;
    }
  }
}
