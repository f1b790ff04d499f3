// The rocket-car study against the thesis (Section 5.4, Table 5.1), Algorithm 1 on the real
// problem, and the limits of validity with an inactive control bound (Section 5.5.4).
#include "gnc/rocket_car/study.hpp"

#include <gtest/gtest.h>

#include "gnc/ocp/validity_limits.hpp"

using namespace gnc;

namespace {

const rocket_car::StudyResult& study() {
  static const rocket_car::StudyResult r = rocket_car::run_study();
  return r;
}

Eigen::VectorXd perturbed(double dr, double dv) {
  Eigen::VectorXd p = rocket_car::nominal_parameters();
  p[rocket_car::kRs] += dr;
  p[rocket_car::kVs] += dv;
  return p;
}

}  // namespace

TEST(RocketCar, ControlSwitchesNearTauPoint65) {
  EXPECT_NEAR(study().switch_tau_ss, 0.65, 0.02);
  EXPECT_NEAR(study().switch_tau_fd, study().switch_tau_ss, 1e-6);
  EXPECT_GT(study().u_ss[0], 0.0);
  EXPECT_LT(study().u_ss[study().u_ss.size() - 1], 0.0);
  EXPECT_NEAR(study().objective_ss, study().objective_fd, 1e-10);
}

TEST(RocketCar, SensitivitiesMatchCommonSense) {  // Section 5.4.1
  const Eigen::MatrixXd& S = study().dudp_ss;
  const int n = static_cast<int>(S.rows());
  // Start and final position act mirrored.
  EXPECT_LT((S.col(rocket_car::kRs) + S.col(rocket_car::kRf)).cwiseAbs().maxCoeff(), 1e-8);
  // More inefficiency needs more thrust before and after the switch.
  EXPECT_GT(S(0, rocket_car::kE), 0.0);
  EXPECT_LT(S(n - 1, rocket_car::kE), 0.0);
  // A longer duration needs less fuel.
  EXPECT_LT(study().dfdp_ss[rocket_car::kTd], 0.0);
}

TEST(RocketCar, TaylorErrorInLineWithTable51) {
  const rocket_car::TableRow& k1 = study().table.at(0);
  EXPECT_NEAR(k1.ss_dr_f, 0.153601, 0.1 * 0.153601);
  EXPECT_NEAR(k1.ss_dv_f, 0.050754, 0.2 * 0.050754);
  // The Taylor steps of SS and FD give the same controls (Section 5.5.1).
  EXPECT_NEAR(k1.fd_open_loop_dr_f, k1.ss_dr_f, 1e-8);
  EXPECT_NEAR(k1.fd_open_loop_dv_f, k1.ss_dv_f, 1e-8);
}

TEST(RocketCar, CorrectorConvergesLikeTable51) {
  const std::vector<rocket_car::TableRow>& t = study().table;
  ASSERT_EQ(t.size(), 8u);
  for (size_t k = 1; k < t.size(); ++k) {
    EXPECT_LT(t[k].ss_dr_f, t[k - 1].ss_dr_f);
    EXPECT_LT(t[k].ss_dv_f, t[k - 1].ss_dv_f);
    EXPECT_LT(t[k].fd_defect_v, t[k - 1].fd_defect_v);
    EXPECT_LT(t[k].fd_open_loop_dr_f, t[k - 1].fd_open_loop_dr_f);
    // FD converges faster than SS (Section 5.5.1).
    EXPECT_LT(t[k].fd_open_loop_dr_f, t[k].ss_dr_f);
  }
  // Thesis: after four corrector steps (k = 5) the error is about 2e-3.
  EXPECT_LT(std::max(t[4].ss_dr_f, t[4].ss_dv_f), 5e-3);
  EXPECT_GT(std::max(t[4].ss_dr_f, t[4].ss_dv_f), 1e-3);
  EXPECT_LT(t[7].ss_dr_f, 2e-4);
}

TEST(RocketCar, CorrectorReachesTheToleranceAndApproximatesTheOptimum) {
  const Eigen::VectorXd p = perturbed(0.2, 0.2);
  for (int arcs : {1, 100}) {
    const rocket_car::Nominal nom = rocket_car::solve(101, arcs, rocket_car::nominal_parameters());
    sensitivity::RealtimeOptions o;
    o.tolerance = 1e-6;
    const sensitivity::RealtimeResult r = sensitivity::realtime_update(nom.sensitivity.data, nom.nlp.transcription(), p, o);
    ASSERT_EQ(r.status, sensitivity::RealtimeStatus::Converged) << sensitivity::to_string(r.status);
    EXPECT_LE(r.history.size(), 15u);
    Eigen::VectorXd g;
    nom.nlp.transcription().evaluate(r.z, p, g);
    EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-6);  // feasible for the perturbed problem
    const rocket_car::Nominal per = rocket_car::solve(101, arcs, p);
    const Eigen::VectorXd u_opt = rocket_car::controls(per.nlp.layout(), per.solution.z);
    const double err = (rocket_car::controls(nom.nlp.layout(), r.z) - u_opt).cwiseAbs().maxCoeff();
    const double nominal_err = (rocket_car::controls(nom.nlp.layout(), nom.solution.z) - u_opt).cwiseAbs().maxCoeff();
    EXPECT_LT(err, 0.2 * nominal_err);  // O(|dp|^2) (5.18c) against O(|dp|); 0.12 measured
  }
}

namespace {

// The rocket car on 21 points with an inactive thrust limit u <= 0.8 (nominal max about 0.77).
rocket_car::Nominal bounded(const Eigen::VectorXd& p) {
  rocket_car::Nlp nlp(rocket_car::RocketCar{}, rocket_car::layout(21, 1), p);
  nlp.set_start_from_controls(Eigen::MatrixXd::Zero(21, 1), Eigen::Vector2d(p[2], p[3]), p[6]);
  nlp.set_control_bounds(0, -0.8, 0.8);
  ocp::NlpSolution s = ocp::solve(nlp, rocket_car::study_solver_options());
  if (!s.success) throw std::runtime_error(s.status_name);
  ocp::KktPoint k = ocp::kkt_point(nlp, s);
  ocp::SensitivityAnalysis a = ocp::analyse(k);
  return rocket_car::Nominal{std::move(nlp), std::move(s), std::move(k), std::move(a)};
}

}  // namespace

TEST(RocketCar, ValidityLimitPredictsTheActivationOfTheThrustLimit) {
  const rocket_car::Nominal nom = bounded(rocket_car::nominal_parameters());
  ASSERT_TRUE(nom.sensitivity.data.active_bounds.empty());
  const ocp::ValidityLimits lim = ocp::validity_limits(nom.kkt, nom.sensitivity);
  // Moving the start back (r_s < 0) lengthens the trip: a thrust value hits +-0.8.
  const double rs_min = lim.lower[rocket_car::kRs];
  ASSERT_TRUE(std::isfinite(rs_min));
  EXPECT_LT(rs_min, 0.0);
  const int ng = nom.nlp.layout().ng();
  EXPECT_GE(lim.lower_cause[rocket_car::kRs], ng);  // a variable bound
  EXPECT_LT(lim.lower_cause[rocket_car::kRs], ng + nom.nlp.layout().n_controls());  // on a control
  // (5.33): linear prediction; check it against re-solved problems on both sides.
  const auto max_thrust = [](double rs) {
    const rocket_car::Nominal n = bounded(perturbed(rs, 0.0));
    return rocket_car::controls(n.nlp.layout(), n.solution.z).cwiseAbs().maxCoeff();
  };
  EXPECT_LT(max_thrust(0.8 * rs_min), 0.8 - 1e-4);
  EXPECT_GT(max_thrust(1.3 * rs_min), 0.8 - 1e-8);
  // (5.39) and (5.60).
  for (int j = 0; j < rocket_car::kNumParams; ++j) {
    if (std::isfinite(lim.delta_max[j]))
      EXPECT_DOUBLE_EQ(lim.weights[j], 1.0 / lim.delta_max[j]);
    else
      EXPECT_LT(lim.weights[j], 1.0 / lim.delta_max.minCoeff());
  }
  EXPECT_NEAR(lim.delta_max[rocket_car::kRs], -rs_min, 1e-15);
}

TEST(RocketCar, AlgorithmOneStopsWhenTheActiveSetChanges) {
  const rocket_car::Nominal nom = bounded(rocket_car::nominal_parameters());
  const ocp::ValidityLimits lim = ocp::validity_limits(nom.kkt, nom.sensitivity);
  const Eigen::VectorXd p = perturbed(3.0 * lim.lower[rocket_car::kRs], 0.0);
  sensitivity::RealtimeOptions o;
  o.clamp_control_bounds = false;
  sensitivity::RealtimeResult r = sensitivity::realtime_update(nom.sensitivity.data, nom.nlp.transcription(), p, o);
  EXPECT_EQ(r.status, sensitivity::RealtimeStatus::ActiveSetChanged);
  EXPECT_GE(r.culprit, 0);
  EXPECT_LT(r.culprit, nom.nlp.layout().n_controls());  // a thrust value crossed its bound
  EXPECT_STREQ(sensitivity::to_string(r.status), "active set changed");
  // With Remark 5.30 the control stays on its bound and the others correct the error.
  o.clamp_control_bounds = true;
  r = sensitivity::realtime_update(nom.sensitivity.data, nom.nlp.transcription(), p, o);
  EXPECT_FALSE(r.clamped.empty());
  for (int i : r.clamped) EXPECT_DOUBLE_EQ(std::fabs(r.z[i]), 0.8);
  EXPECT_EQ(r.status, sensitivity::RealtimeStatus::Converged) << sensitivity::to_string(r.status);
}
