// Parametric sensitivities from the KKT system against central finite differences of
// re-solved NLPs (single shooting, multiple shooting, full discretisation), the
// linear-quadratic special case (Section 5.5.2), and the analysis errors.
#include "gnc/ocp/sensitivity_analysis.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "gnc/rocket_car/study.hpp"

using namespace gnc;

namespace {

constexpr int kLu = 21;

}  // namespace

class SensitivityVsFiniteDifferences : public ::testing::TestWithParam<int> {};

TEST_P(SensitivityVsFiniteDifferences, ToRelativeOneEMinusFive) {
  const int arcs = GetParam();
  const Eigen::VectorXd p0 = rocket_car::nominal_parameters();
  rocket_car::Nominal nom = rocket_car::solve(kLu, arcs, p0);
  const sensitivity::SensitivityData& d = nom.sensitivity.data;
  const double h = 1e-4;
  auto resolve = [&](int j, double dp) {
    Eigen::VectorXd p = p0;
    p[j] += dp;
    nom.nlp.set_parameters(p);
    ocp::NlpSolution sol = ocp::solve(nom.nlp, rocket_car::study_solver_options(), &nom.solution);
    EXPECT_TRUE(sol.success) << sol.status_name;
    return sol;
  };
  for (int j = 0; j < rocket_car::kNumParams; ++j) {
    const ocp::NlpSolution a = resolve(j, h), b = resolve(j, -h);
    Eigen::VectorXd fd = (a.z - b.z) / (2 * h);
    double dfd = (a.f - b.f) / (2 * h);
    if (j == rocket_car::kVs || j == rocket_car::kVf) {
      // v_s = v_f = 0: the car starts and arrives at rest, where the drag c_D v|v| is C^1 but
      // not C^2, so second derivatives of the solution map jump at these parameter values and
      // a central difference has an O(h) error. Use the one-sided second-order difference
      // from the side v > 0 instead.
      const ocp::NlpSolution a2 = resolve(j, 2 * h);
      fd = (-3.0 * nom.solution.z + 4.0 * a.z - a2.z) / (2 * h);
      dfd = (-3.0 * nom.solution.f + 4.0 * a.f - a2.f) / (2 * h);
    }
    EXPECT_LT((fd - d.dzdp.col(j)).norm(), 1e-5 * d.dzdp.col(j).norm())
        << "arcs " << arcs << " parameter " << rocket_car::parameter_name(j);
    EXPECT_NEAR(dfd, nom.sensitivity.dfdp[j], 1e-6 * (1 + std::fabs(nom.sensitivity.dfdp[j])));  // (5.71)
  }
}

INSTANTIATE_TEST_SUITE_P(SingleMultipleFull, SensitivityVsFiniteDifferences, ::testing::Values(1, 4, kLu - 1));

TEST(Sensitivity, ConstraintPerturbationMatrixInvertsTheActiveJacobian) {
  const rocket_car::Nominal nom = rocket_car::solve(kLu, 5, rocket_car::nominal_parameters());
  const sensitivity::SensitivityData& d = nom.sensitivity.data;
  const int nz = static_cast<int>(d.z0.size());
  ASSERT_EQ(d.na(), nom.nlp.layout().n_eq());  // equalities only
  Eigen::MatrixXd Ga(d.na(), nz);
  for (int a = 0; a < d.na(); ++a) Ga.row(a) = nom.kkt.jac.row(d.active_constraints[a]).head(nz);
  EXPECT_LT((Ga * d.dzdq - Eigen::MatrixXd::Identity(d.na(), d.na())).norm(), 1e-10);  // (5.16)
  // Shifting psi_f by q is shifting r_f: dz/dq_{psi_f,r} = dz/dp_{r_f}.
  const int a = nom.nlp.layout().final(0);
  EXPECT_LT((d.dzdq.col(a) - d.dzdp.col(rocket_car::kRf)).norm(), 1e-10);
}

TEST(Sensitivity, LinearQuadraticCaseTaylorStepIsExact) {
  Eigen::VectorXd p0 = rocket_car::nominal_parameters();
  p0[rocket_car::kE] = 0.0;
  p0[rocket_car::kCd] = 0.0;
  Eigen::VectorXd p = p0;
  p[rocket_car::kRs] += 0.2;  // (5.20) and a change of the target
  p[rocket_car::kVs] += 0.2;
  p[rocket_car::kRf] -= 0.1;
  p[rocket_car::kVf] += 0.05;
  for (int arcs : {1, kLu - 1}) {
    const rocket_car::Nominal nom = rocket_car::solve(kLu, arcs, p0);
    const rocket_car::Nominal per = rocket_car::solve(kLu, arcs, p);
    sensitivity::RealtimeOptions o;
    o.tolerance = 1e-10;
    const sensitivity::RealtimeResult r =
        sensitivity::realtime_update(nom.sensitivity.data, nom.nlp.transcription(), p, o);
    EXPECT_EQ(r.status, sensitivity::RealtimeStatus::Converged);
    EXPECT_EQ(r.history.size(), 1u);  // the Taylor step alone (Corollary 5.25)
    EXPECT_LT((r.z - per.solution.z).cwiseAbs().maxCoeff(), 1e-10) << "arcs " << arcs;
  }
}

namespace {

ocp::KktPoint tiny(const Eigen::Matrix2d& H, const Eigen::MatrixXd& G) {
  ocp::KktPoint k;
  k.z = Eigen::Vector2d(0.5, 0.5);
  k.p = Eigen::VectorXd::Zero(1);
  const int ng = static_cast<int>(G.rows());
  k.g = Eigen::VectorXd::Zero(ng);
  k.grad_f = Eigen::VectorXd::Zero(3);
  k.jac = Eigen::MatrixXd::Zero(ng, 3);
  k.jac.leftCols(2) = G;
  k.lambda = Eigen::VectorXd::Zero(ng);
  k.z_L = k.z_U = Eigen::VectorXd::Zero(2);
  k.z_lower = Eigen::VectorXd::Constant(2, -std::numeric_limits<double>::infinity());
  k.z_upper = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::infinity());
  k.hessian = [H](const Eigen::VectorXd&) {
    Eigen::MatrixXd Hv = Eigen::MatrixXd::Zero(3, 3);
    Hv.topLeftCorner(2, 2) = H;
    return Hv;
  };
  k.n_eq = ng;
  return k;
}

std::string error_of(const ocp::KktPoint& k, const ocp::ActiveSetOptions& o = {}) {
  try {
    ocp::analyse(k, o);
  } catch (const ocp::SensitivityError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Sensitivity, ClearErrorsForDegenerateKktPoints) {
  const Eigen::Matrix2d indefinite = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  EXPECT_NE(error_of(tiny(indefinite, Eigen::MatrixXd::Zero(0, 2))).find("second-order"), std::string::npos);
  Eigen::MatrixXd G(1, 2);
  G << 1.0, 0.0;  // on the null space (0, 1) the Hessian is -1
  EXPECT_NE(error_of(tiny(indefinite, G)).find("second-order"), std::string::npos);
  G << 0.0, 1.0;  // on (1, 0) it is +1: fine
  EXPECT_EQ(error_of(tiny(indefinite, G)), "");
  Eigen::MatrixXd G2(2, 2);
  G2 << 1.0, 1.0, 2.0, 2.0;
  EXPECT_NE(error_of(tiny(Eigen::Matrix2d::Identity(), G2)).find("LICQ"), std::string::npos);
  ocp::ActiveSetOptions no_sosc;
  no_sosc.check_second_order = false;
  EXPECT_NE(error_of(tiny(Eigen::Matrix2d::Zero(), Eigen::MatrixXd::Zero(0, 2)), no_sosc).find("singular"),
            std::string::npos);
}
