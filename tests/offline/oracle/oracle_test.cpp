// The oracle (libs/offline/oracle, docs/montecarlo.md "Oracle"): its miss term against the great-circle
// distance, its exact derivatives against central differences (and the fixed-size duals against
// the run-time sized ones), the undispersed case flown to within 0.1 km of the target by the
// campaign's own run, and dispersed cases where it is never worse than the open-loop nominal bank.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/campaign/dispersion.hpp"
#include "gnc/campaign/guidance_modes.hpp"
#include "gnc/campaign/runner.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/ocp/ocp_nlp.hpp"
#include "gnc/oracle/oracle.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/load.hpp"

namespace {

using namespace gnc;

const scenario::Scenario& base() {
  static const scenario::Scenario s =
      scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_montecarlo.yaml");
  return s;
}

// The campaign's modes oracle, open_loop and predictor_corrector on the base scenario (the
// nominal oracle solved once).
const std::vector<campaign::GuidanceMode>& modes() {
  static const std::vector<campaign::GuidanceMode> m =
      campaign::make_modes({"oracle", "open_loop", "predictor_corrector"}, base());
  return m;
}

scenario::Scenario case_of(uint64_t k, size_t mode) {
  return campaign::case_scenario(base(), modes()[mode], base().seed, k);
}

// A layout of the oracle's problem with a start integrated from a constant bank acceleration.
struct Start {
  sensitivity::Layout layout;
  Eigen::VectorXd z, p;
};
Start start_of(const oracle::World& w) {
  Start s;
  sensitivity::Layout& L = s.layout;
  L.nx = oracle::kNumStates, L.nu = 1, L.nc = oracle::kNumPath, L.n_initial = 8, L.n_final = 1;
  L.free_duration = true;
  L.tau = sensitivity::equidistant_grid(21);
  L.nodes = sensitivity::shooting_nodes(21, 5);
  s.p = Eigen::Vector2d(w.target_longitude_rad, w.target_latitude_rad);
  ocp::OcpNlp<oracle::OracleProblem> nlp(oracle::OracleProblem(w, {}), L, s.p);
  Eigen::Matrix<double, oracle::kNumStates, 1> x0;
  x0 << w.entry, 0.2, 0.0;
  nlp.set_start_from_controls(Eigen::MatrixXd::Constant(21, 1, 0.004), x0, 230.0);
  s.z = nlp.start();
  return s;
}

// The same problem differentiated with the run-time sized duals (DualsFor's default).
struct RunTimeSized : oracle::OracleProblem {
  using OracleProblem::OracleProblem;
};

}  // namespace

TEST(Oracle, MissTermIsTheGreatCircleDistance) {
  const oracle::World w = oracle::make_world(base());
  const oracle::OracleProblem pb(w, {});
  const double aim[2] = {w.target_longitude_rad, w.target_latitude_rad};
  for (double d_km : {1.0, 10.0, 40.0}) {
    double xf[oracle::kNumStates] = {10e3, 0.0, 0.0, w.target_velocity_mps, 0.0, 0.0, 0.0, 0.0};
    xf[oracle::kXLon] = aim[0] + 0.6 * d_km * 1e3 / models::kMarsRadius;
    xf[oracle::kXLat] = aim[1] - 0.8 * d_km * 1e3 / models::kMarsRadius;
    const double chord_m = std::sqrt(pb.mayer(xf, 0.0, aim)) * pb.weights().miss_scale_m;
    const double theta = guidance::central_angle(xf[1], xf[2], aim[0], aim[1]);
    EXPECT_NEAR(chord_m, 2.0 * models::kMarsRadius * std::sin(theta / 2.0), 1e-6) << d_km;
    // Against the arc r theta: short by theta^2 / 24, 0.2 m at 40 km.
    EXPECT_NEAR(chord_m, models::kMarsRadius * theta, models::kMarsRadius * theta * theta * theta / 20.0) << d_km;
  }
}

TEST(Oracle, DerivativesAgainstCentralDifferences) {
  const oracle::World w = oracle::make_world(case_of(3, 0));  // a dispersed world: wind, sines, J2
  const Start s = start_of(w);
  ocp::OcpNlp<oracle::OracleProblem> nlp(oracle::OracleProblem(w, {}), s.layout, s.p);
  ocp::FirstOrder fo;
  nlp.derivatives().first_order(s.z, s.p, fo);
  const sensitivity::Layout& L = s.layout;
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(L.ng(), -1.0, 1.0);
  const Eigen::MatrixXd H = nlp.derivatives().hessian(s.z, s.p, 0.7, lambda);
  // Columns: a control, a node's altitude, heading and bank rate, the duration.
  for (int c : {L.u(7, 0), L.x(2, oracle::kXH), L.x(3, oracle::kXChi), L.x(1, oracle::kXSigmaRate), L.td()}) {
    const double h = 1e-6 * std::max(1.0, std::fabs(s.z[c]));
    Eigen::VectorXd zp = s.z, zm = s.z;
    zp[c] += h, zm[c] -= h;
    ocp::FirstOrder fp, fm;
    nlp.derivatives().first_order(zp, s.p, fp);
    nlp.derivatives().first_order(zm, s.p, fm);
    const Eigen::VectorXd dg = (fp.g - fm.g) / (2.0 * h);
    EXPECT_LT((dg - fo.jac.col(c)).norm(), 1e-5 * std::max(1.0, dg.norm())) << "column " << c;
    EXPECT_NEAR((fp.f - fm.f) / (2.0 * h), fo.grad_f[c], 1e-5 * std::max(1.0, std::fabs(fo.grad_f[c])));
    // Hessian of 0.7 f + lambda^T g: the difference of its gradient.
    const Eigen::VectorXd gp = 0.7 * fp.grad_f + fp.jac.transpose() * lambda;
    const Eigen::VectorXd gm = 0.7 * fm.grad_f + fm.jac.transpose() * lambda;
    const Eigen::VectorXd dh = ((gp - gm) / (2.0 * h)).head(L.nz());
    EXPECT_LT((dh - H.col(c).head(L.nz())).norm(), 1e-4 * std::max(1.0, dh.norm())) << "Hessian column " << c;
  }
}

TEST(Oracle, FixedSizeDualsEqualTheRunTimeSizedOnes) {
  const oracle::World w = oracle::make_world(case_of(3, 0));
  const Start s = start_of(w);
  ocp::OcpNlp<oracle::OracleProblem> fixed(oracle::OracleProblem(w, {}), s.layout, s.p);
  ocp::OcpNlp<RunTimeSized> sized(RunTimeSized(w, {}), s.layout, s.p);
  ocp::FirstOrder a, b;
  fixed.derivatives().first_order(s.z, s.p, a);
  sized.derivatives().first_order(s.z, s.p, b);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.jac, b.jac);
  EXPECT_EQ(a.grad_f, b.grad_f);
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(s.layout.ng(), 0.3);
  const Eigen::MatrixXd ha = fixed.derivatives().hessian(s.z, s.p, 1.0, lambda);
  const Eigen::MatrixXd hb = sized.derivatives().hessian(s.z, s.p, 1.0, lambda);
  EXPECT_LE((ha - hb).cwiseAbs().maxCoeff(), 1e-13 * hb.cwiseAbs().maxCoeff());
}

// A start solved on another number of arcs is refused before its variables are read.
TEST(Oracle, AStartOfAnotherLayoutIsRefused) {
  const oracle::World w = oracle::make_world(base());
  oracle::Solution start;
  start.tau = sensitivity::equidistant_grid(81);
  start.z = Eigen::VectorXd::Constant(250, 1.0);  // 81 controls, 21 nodes of 8 states, the duration: 20 arcs
  try {
    oracle::solve(w, start, w.target_longitude_rad, w.target_latitude_rad);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("250 variables, the layout of 40 arcs 410"), std::string::npos) << e.what();
  }
}

// The undispersed entry (the base scenario as it is): the campaign's run of the oracle's schedule,
// navigation noise and all, ends within 0.1 km of the target, inside every limit.
TEST(Oracle, UndispersedCaseEndsWithin100Metres) {
  scenario::Scenario s = base();
  modes()[0].configure(s);
  ASSERT_EQ(s.guidance.trajectory_update.mode, scenario::UpdateMode::OpenLoop);
  const nodes::RunSummary r = launch::run_in_process(s).summary;
  ASSERT_EQ(r.result.status, msg::RunStatus::Completed);
  EXPECT_EQ(r.result.message, "target energy reached");
  EXPECT_LT(r.miss.horizontal_km, 0.1);
  EXPECT_LE(r.result.dynamic_pressure_pa, scenario::max_dynamic_pressure_pa(s));
  EXPECT_LT(r.peaks.heat_flux_kw_m2, 1600.0);
  EXPECT_LT(r.peaks.dynamic_pressure_kpa, 17.0);
  EXPECT_LT(r.peaks.load_factor_g, 15.0);
}

// Dispersed cases whose open-loop nominal bank ends 33, 80 and 97 km off: the oracle, flown by the
// campaign's run, is never worse (and here ends within 0.1 km, inside the parachute limit).
TEST(Oracle, NeverWorseThanTheOpenLoopNominalBank) {
  for (uint64_t k : {0u, 6u, 7u}) {
    const nodes::RunSummary o = launch::run_in_process(case_of(k, 0)).summary;
    const nodes::RunSummary n = launch::run_in_process(case_of(k, 1)).summary;
    ASSERT_EQ(o.result.status, msg::RunStatus::Completed) << k;
    EXPECT_LE(o.miss.horizontal_km, n.miss.horizontal_km) << k;
    EXPECT_LT(o.miss.horizontal_km, 0.1) << k << ": open loop " << n.miss.horizontal_km << " km";
    EXPECT_LE(o.result.dynamic_pressure_pa, scenario::max_dynamic_pressure_pa(base())) << k;
  }
}

// Cases whose solve from the nominal alone ended 19-22 km off (a local minimum: the bank reversals
// of the other lateral sense), where the predictor-corrector's run ends 3.0, 3.7 and 3.8 km off:
// the oracle, flown by the campaign's run, ends at most 0.1 km farther than the
// predictor-corrector's (here within 0.1 km of the target), inside the parachute limit.
TEST(Oracle, NeverWorseThanThePredictorCorrector) {
  for (uint64_t k : {38u, 170u, 26u}) {
    const nodes::RunSummary o = launch::run_in_process(case_of(k, 0)).summary;
    const nodes::RunSummary pc = launch::run_in_process(case_of(k, 2)).summary;
    ASSERT_EQ(o.result.status, msg::RunStatus::Completed) << k;
    EXPECT_LE(o.miss.horizontal_km, pc.miss.horizontal_km + 0.1)
        << k << ": oracle " << o.miss.horizontal_km << " km, predictor-corrector " << pc.miss.horizontal_km;
    EXPECT_LE(o.result.dynamic_pressure_pa, scenario::max_dynamic_pressure_pa(base())) << k;
  }
}
