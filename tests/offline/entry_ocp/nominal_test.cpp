// The nominal solution of Problem 6.15 (81 points, 20 arcs): convergence, path-constraint
// margins, terminal velocity, objective split, re-integration with the libs/flight/models EOM, and the
// KKT sensitivities against finite differences of re-solved NLPs.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/entry/reference_output.hpp"
#include "gnc/entry_ocp/energy_nlp.hpp"
#include "gnc/entry_ocp/objective_split.hpp"
#include "gnc/entry_ocp/preparation_report.hpp"
#include "gnc/models/rk4.hpp"
#include "gnc/ocp/kkt_point.hpp"
#include "nominal_fixture.hpp"

namespace ge = gnc::entry;
namespace eo = gnc::entry_ocp;
namespace gm = gnc::models;

TEST(EntryNominal, ConvergesWithThesisFigures) {
  const eo::Solved& s = entry_test::nominal();
  ASSERT_TRUE(s.solution.success) << s.solution.status_name;
  const eo::NominalFigures f = eo::nominal_figures(entry_test::time_problem(), s, entry_test::p0());
  // Thesis: v_f near 441 m/s (decision: 430 target, 450 bound; the normalisation is fitted to 441).
  EXPECT_NEAR(f.final_velocity, 441.0, 1.5);
  EXPECT_GT(f.duration_s, 200.0);
  EXPECT_LT(f.duration_s, 300.0);
  // Table G.1: heat 31 %, vertical lift 38 %, bank rate 23 % (8 % terminal velocity cannot be
  // reached in this model: docs/entry_ocp.md); the fitted terms are 0.491 / 0.608 / 0.359.
  EXPECT_NEAR(f.split.term[1], 0.491, 0.02);
  EXPECT_NEAR(f.split.term[2], 0.608, 0.03);
  EXPECT_NEAR(f.split.term[3], 0.359, 0.03);
  EXPECT_NEAR(f.split.total(), s.solution.f, 1e-9 * s.solution.f);
  // Path constraints inactive with margin (at least 20 % below every Table 6.2 limit).
  EXPECT_GT(f.heat_margin, 0.2);
  EXPECT_GT(f.pressure_margin, 0.2);
  EXPECT_GT(f.load_margin, 0.2);
  // Boundary conditions met.
  const gnc::sensitivity::Layout& L = s.nlp.layout();
  const Eigen::VectorXd& z = s.solution.z;
  const int last = L.lx() - 1;
  EXPECT_NEAR(z[L.x(last, ge::kXH)], 10e3, 1e-4);
  EXPECT_NEAR(z[L.x(last, ge::kXLon)], 11.3 * gm::kDegToRad, 1e-9);
  EXPECT_NEAR(z[L.x(last, ge::kXLat)], 23.3 * gm::kDegToRad, 1e-9);
  EXPECT_NEAR(z[L.x(0, ge::kXV)], 5440.8, 1e-6);
}

TEST(EntryNominal, FineRk4WithModelsEomMatchesTranscription) {
  const eo::Solved& s = entry_test::nominal();
  const gnc::sensitivity::Layout& L = s.nlp.layout();
  const Eigen::VectorXd& z = s.solution.z;
  const Eigen::MatrixXd X = s.nlp.transcription().integrated_states(z, entry_test::p0());
  const double td = z[L.td()];
  using Y = Eigen::Matrix<double, 7, 1>;
  // sigma_dot linear between grid points, the translational rates from gm::time_rates.
  auto u_at = [&](double t) {
    const double tau = std::clamp(t / td, 0.0, 1.0);
    int i = std::min(static_cast<int>(tau * (L.lu() - 1)), L.lu() - 2);
    const double w = (tau - L.tau[i]) / (L.tau[i + 1] - L.tau[i]);
    return (1 - w) * z[L.u(i, 0)] + w * z[L.u(i + 1, 0)];
  };
  auto f = [&](double t, const Y& y) {
    gm::StateVector<double> x = y.head<6>();
    Y d;
    d.head<6>() = gm::time_rates(entry_test::model(), x, y[6]);
    d[6] = u_at(t);
    return d;
  };
  Y y;
  for (int j = 0; j < 7; ++j) y[j] = z[L.x(0, j)];
  const int sub = 40;  // steps per grid interval (~0.08 s)
  double t = 0.0;
  for (int i = 0; i + 1 < L.lu(); ++i) {
    const double h = td * (L.tau[i + 1] - L.tau[i]) / sub;
    for (int k = 0; k < sub; ++k, t += h) y = gm::rk4_step(f, t, y, h);
    EXPECT_NEAR(y[ge::kXH], X(i + 1, ge::kXH), 2.0) << "grid point " << i + 1;
    EXPECT_NEAR(y[ge::kXV], X(i + 1, ge::kXV), 0.2) << "grid point " << i + 1;
    EXPECT_NEAR(y[ge::kXGamma], X(i + 1, ge::kXGamma), 1e-4) << "grid point " << i + 1;
  }
  EXPECT_NEAR(y[ge::kXLon], X(L.lu() - 1, ge::kXLon), 1e-6);
}

TEST(EntryNominal, ReferenceOutputFollowsTheSolution) {
  const eo::Solved& s = entry_test::nominal();
  const gnc::sensitivity::Layout& L = s.nlp.layout();
  const gnc::msg::ReferenceTrajectory r =
      ge::reference_from_solution(entry_test::time_problem(), L, s.solution.z, entry_test::p0(), 5.0);
  ASSERT_EQ(static_cast<int>(r.energy_jkg.size()), L.lu());
  for (int i = 1; i < L.lu(); ++i) EXPECT_LT(r.energy_jkg[i], r.energy_jkg[i - 1]) << i;
  EXPECT_DOUBLE_EQ(r.time_s.front(), 5.0);
  EXPECT_NEAR(r.time_s.back(), 5.0 + s.solution.z[L.td()], 1e-9);
  // Drag and L/D at the end from the model directly.
  const double h = r.altitude_m.back(), v = r.velocity_mps.back();
  const auto atm = entry_test::model().atmosphere.eval(h);
  const auto co = entry_test::model().aero.eval(v / atm.c);
  EXPECT_NEAR(r.drag_mps2.back(), 0.5 * atm.rho * v * v * co.cd * 6.1575 / 1050.0, 1e-9);
  EXPECT_NEAR(r.lod_vertical.back(), co.cl / co.cd * std::cos(r.bank_rad.back()), 1e-12);
  EXPECT_NEAR(r.energy_jkg.back(), 0.5 * v * v - (gm::kMarsMu / (gm::kMarsRadius + h) - gm::kMarsMu / gm::kMarsRadius),
              1e-6);
}

TEST(EntryNominal, KktSensitivitiesMatchResolvedNlps) {
  const eo::Solved& s = entry_test::nominal();
  const gnc::sensitivity::Layout& L = s.nlp.layout();
  eo::EntryNlp nlp = s.nlp;
  const gnc::ocp::SensitivityAnalysis a = gnc::ocp::analyse(gnc::ocp::kkt_point(nlp, s.solution));
  struct Case { int j; double step; };
  for (const Case c : {Case{ge::kDD, 1e-3}, Case{ge::kHs, 20.0}, Case{ge::kVs, 0.5}}) {
    Eigen::VectorXd zp[2];
    for (int side = 0; side < 2; ++side) {
      Eigen::VectorXd p = entry_test::p0();
      p[c.j] += side == 0 ? c.step : -c.step;
      const eo::Solved r = eo::solve_warm(entry_test::time_problem(), L, p, s.solution.z, &s.solution);
      ASSERT_TRUE(r.solution.success) << ge::parameter_name(c.j) << ": " << r.solution.status_name;
      zp[side] = r.solution.z;
    }
    const Eigen::VectorXd fd = (zp[0] - zp[1]) / (2 * c.step);
    const Eigen::VectorXd kkt = a.data.dzdp.col(c.j);
    // controls and duration (the quantities Theta adapts first)
    const Eigen::VectorXd du = (fd - kkt).head(L.n_controls());
    EXPECT_LT(du.norm(), 2e-3 * kkt.head(L.n_controls()).norm()) << ge::parameter_name(c.j);
    EXPECT_NEAR(fd[L.td()], kkt[L.td()], 2e-3 * std::fabs(kkt[L.td()]) + 1e-9) << ge::parameter_name(c.j);
    EXPECT_LT((fd - kkt).norm(), 2e-3 * kkt.norm()) << ge::parameter_name(c.j);
  }
}

TEST(EntryNominal, LocalErrorEstimateIsFifthOrder) {
  const eo::Solved& s = entry_test::nominal();
  const gnc::sensitivity::Layout& L = s.nlp.layout();
  const gnc::sensitivity::Layout fine =
      eo::make_layout(gnc::sensitivity::equidistant_grid(2 * L.lu() - 1), eo::Method::MultipleShooting, 20);
  const Eigen::VectorXd zf = eo::interpolate_solution(entry_test::time_problem(), L, s.solution.z, entry_test::p0(), fine);
  const std::vector<double> e1 = eo::local_errors(entry_test::time_problem(), L, s.solution.z, entry_test::p0());
  const std::vector<double> e2 = eo::local_errors(entry_test::time_problem(), fine, zf, entry_test::p0());
  // Sum over pairs of fine steps covering one coarse step. RK4 local error O(h^5): halving h
  // divides a step's error by about 32, so a coarse step's error by about 16 (two fine steps).
  // Steps where the tabulated models are not smooth (spline knots, the aero table's clamped
  // ends) converge more slowly; the median ratio is the order check.
  std::vector<double> r;
  for (size_t i = 0; i < e1.size(); ++i) r.push_back(e1[i] / (e2[2 * i] + e2[2 * i + 1]));
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  const double median = r[r.size() / 2];
  EXPECT_GT(median, 10.0);
  EXPECT_LT(median, 24.0);
}

// Problem 6.21 solved from the time-domain nominal mapped into energy: the thesis finds both
// formulations' optimal values equal to 1e-3 and their controls to 1e-2 (Section 6.3.1).
TEST(EntryNominal, EnergyDomainAgreesWithTimeDomain) {
  const eo::Solved& s = entry_test::nominal();
  const ge::EnergyProblem ep(entry_test::model(), ge::ProblemConfig{});
  const eo::EnergySolved e = eo::solve_energy_from_time(ep, s, entry_test::p0());
  ASSERT_TRUE(e.solution.success) << e.solution.status_name;
  EXPECT_NEAR(e.solution.f, s.solution.f, 1e-3 * s.solution.f);
  const gnc::sensitivity::Layout& Lt = s.nlp.layout();
  const gnc::sensitivity::Layout& Le = e.nlp.layout();
  EXPECT_NEAR(e.solution.z[Le.x(Le.lx() - 1, ge::kXV)], s.solution.z[Lt.x(Lt.lx() - 1, ge::kXV)], 0.5);
  // The energy drop E_f - E_s from (2.20) at the two ends.
  const double es = 0.5 * 5440.8 * 5440.8 - (gm::kMarsMu / (gm::kMarsRadius + 120e3) - gm::kMarsMu / gm::kMarsRadius);
  EXPECT_NEAR(e.solution.z[Le.td()], -es, 0.02 * es);
  // Controls point by point (the same state at each grid point): within 1e-2 of the largest.
  const double umax = s.solution.z.head(Lt.lu()).cwiseAbs().maxCoeff();
  for (int i = 0; i < Lt.lu(); ++i) EXPECT_NEAR(e.solution.z[Le.u(i, 0)], s.solution.z[Lt.u(i, 0)], 1e-2 * umax) << i;
}
