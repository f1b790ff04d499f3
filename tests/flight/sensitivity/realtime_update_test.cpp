// Algorithm 1 on small problems whose solution map is known in closed form.
#include "gnc/sensitivity/realtime_update.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace gnc::sensitivity;

namespace {

// g(z, p) = z^2 - p (one equality, also the "defect" of one state); solution z*(p) = sqrt(p).
struct Sqrt : ConstraintFunction {
  void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    g.resize(1);
    g[0] = z[0] * z[0] - p[0];
  }
};

SensitivityData sqrt_data() {
  SensitivityData d;
  d.z0 = Eigen::VectorXd::Constant(1, 1.0);
  d.p0 = Eigen::VectorXd::Constant(1, 1.0);
  d.dzdp = Eigen::MatrixXd::Constant(1, 1, 0.5);  // d sqrt(p)/dp at 1
  d.dzdq = Eigen::MatrixXd::Constant(1, 1, 0.5);  // g_z dz/dq = 1
  d.z_offset = d.z0 - d.dzdp * d.p0;
  d.mu0 = Eigen::VectorXd::Zero(1);
  d.dmudp = Eigen::MatrixXd::Zero(1, 1);
  d.dmudq = Eigen::MatrixXd::Zero(1, 1);
  d.active_constraints = {0};
  d.n_eq = 1;
  d.z_lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
  d.z_upper = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  d.nx = 1;
  d.defects_per_state = 1;
  return d;
}

Eigen::VectorXd p1(double v) { return Eigen::VectorXd::Constant(1, v); }

}  // namespace

TEST(RealtimeUpdate, TaylorStepThenCorrectorConvergesToTheFixpoint) {
  const RealtimeResult r = realtime_update(sqrt_data(), Sqrt{}, p1(1.2), RealtimeOptions{});
  ASSERT_EQ(r.status, RealtimeStatus::Converged);
  EXPECT_NEAR(r.history[0].error, 0.01, 1e-15);  // Taylor: z = 1.1, g = 1.21 - 1.2
  EXPECT_NEAR(r.z[0], std::sqrt(1.2), 1e-6);
  for (size_t k = 1; k < r.history.size(); ++k) EXPECT_LT(r.history[k].error, r.history[k - 1].error);
}

TEST(RealtimeUpdate, LinearConstraintIsSolvedByTheTaylorStep) {
  struct Linear : ConstraintFunction {
    void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
      g.resize(1);
      g[0] = 2.0 * z[0] - p[0];
    }
  };
  SensitivityData d = sqrt_data();
  d.z0[0] = 0.5;
  d.dzdp(0, 0) = 0.5;
  d.z_offset = d.z0 - d.dzdp * d.p0;
  const RealtimeResult r = realtime_update(d, Linear{}, p1(3.0), RealtimeOptions{});
  ASSERT_EQ(r.status, RealtimeStatus::Converged);
  EXPECT_EQ(r.history.size(), 1u);
  EXPECT_DOUBLE_EQ(r.z[0], 1.5);
}

TEST(RealtimeUpdate, IterationLimit) {
  RealtimeOptions o;
  o.max_iterations = 2;
  o.tolerance = 1e-14;
  const RealtimeResult r = realtime_update(sqrt_data(), Sqrt{}, p1(1.2), o);
  EXPECT_EQ(r.status, RealtimeStatus::IterationLimit);
  EXPECT_EQ(r.history.size(), 2u);
  EXPECT_STREQ(to_string(r.status), "iteration limit");
}

TEST(RealtimeUpdate, WrongCorrectionDirectionViolatesContraction) {
  SensitivityData d = sqrt_data();
  d.dzdq(0, 0) = -0.5;  // pushes the wrong way: the error grows
  RealtimeResult r = realtime_update(d, Sqrt{}, p1(1.2), RealtimeOptions{});
  EXPECT_EQ(r.status, RealtimeStatus::ContractionViolated);
  RealtimeOptions o;
  o.check_contraction = false;
  r = realtime_update(d, Sqrt{}, p1(1.2), o);
  EXPECT_EQ(r.status, RealtimeStatus::DefectsDiverged);  // (5.29) with one state
  EXPECT_EQ(r.history.size(), 2u);
}

TEST(RealtimeUpdate, RelaxedContractionToleratesAGrowingError) {
  SensitivityData d = sqrt_data();
  d.dzdq(0, 0) = -0.02;  // error grows by a factor < 2 per step
  RealtimeOptions o;
  o.check_defects = false;
  o.max_iterations = 3;
  EXPECT_EQ(realtime_update(d, Sqrt{}, p1(1.2), o).status, RealtimeStatus::IterationLimit);
  o.contraction_factor = 0.99;
  EXPECT_EQ(realtime_update(d, Sqrt{}, p1(1.2), o).status, RealtimeStatus::ContractionViolated);
}

TEST(RealtimeUpdate, NewlyViolatedBoundChangesTheActiveSetOrIsClamped) {
  SensitivityData d = sqrt_data();
  d.z_upper[0] = 1.05;  // Taylor step gives 1.1
  RealtimeResult r = realtime_update(d, Sqrt{}, p1(1.2), RealtimeOptions{});
  EXPECT_EQ(r.status, RealtimeStatus::ActiveSetChanged);  // a state bound: abort
  EXPECT_EQ(r.culprit, 0);
  d.n_controls = 1;  // a pure control bound: Remark 5.30 fixes it on the bound
  r = realtime_update(d, Sqrt{}, p1(1.2), RealtimeOptions{});
  EXPECT_EQ(r.clamped, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(r.z[0], 1.05);
  EXPECT_NE(r.status, RealtimeStatus::Converged);  // nothing else can remove the error
}

TEST(RealtimeUpdate, ViolatedInactiveInequalityChangesTheActiveSet) {
  struct WithInequality : Sqrt {
    void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
      g.resize(2);
      g[0] = z[0] * z[0] - p[0];
      g[1] = z[0] - 1.08;  // inactive at the nominal z = 1
    }
  };
  const RealtimeResult r = realtime_update(sqrt_data(), WithInequality{}, p1(1.2), RealtimeOptions{});
  EXPECT_EQ(r.status, RealtimeStatus::ActiveSetChanged);
  EXPECT_EQ(r.culprit, 1);
}

TEST(RealtimeUpdate, NegativeMultiplierEstimateDeactivates) {
  SensitivityData d = sqrt_data();
  d.n_eq = 0;  // the constraint is an active inequality (and no defect)
  d.nx = 0;
  d.defects_per_state = 0;
  d.mu0[0] = 0.1;
  d.dmudp(0, 0) = -1.0;
  const RealtimeResult r = realtime_update(d, Sqrt{}, p1(1.2), RealtimeOptions{});
  EXPECT_EQ(r.status, RealtimeStatus::Deactivated);
  EXPECT_NEAR(r.mu[0], -0.1, 1e-15);
}

TEST(RealtimeUpdate, BadInput) {
  EXPECT_EQ(realtime_update(sqrt_data(), Sqrt{}, Eigen::VectorXd::Zero(2), RealtimeOptions{}).status,
            RealtimeStatus::BadInput);
}

// The Broyden corrector (RealtimeOptions::broyden) on g(z, p) = z0^2 + z0^3 - p with a second,
// free variable z1: fewer iterations than the fixed-matrix iteration (5.17) to the same root,
// and the corrections stay in the range of dz/dq (z1 keeps its Taylor-step value).
TEST(RealtimeUpdate, BroydenCorrectorConvergesFasterWithinTheRangeOfDzdq) {
  struct Cubic : ConstraintFunction {
    void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
      g.resize(1);
      g[0] = z[0] * z[0] + z[0] * z[0] * z[0] - p[0];
    }
  };
  SensitivityData d = sqrt_data();
  d.z0 = Eigen::Vector2d(1.0, 0.3);
  d.p0 = p1(2.0);
  d.dzdp = Eigen::Matrix<double, 2, 1>(0.2, 0.1);  // g_z0 = 5 at z0 = 1
  d.dzdq = Eigen::Matrix<double, 2, 1>(0.2, 0.0);
  d.z_offset = d.z0 - d.dzdp * d.p0;
  d.z_lower = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  d.z_upper = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  RealtimeOptions o;
  o.tolerance = 1e-12;
  o.max_iterations = 60;
  o.broyden = false;
  const RealtimeResult fixed = realtime_update(d, Cubic{}, p1(3.0), o);
  o.broyden = true;
  const RealtimeResult broyden = realtime_update(d, Cubic{}, p1(3.0), o);
  ASSERT_EQ(fixed.status, RealtimeStatus::Converged);
  ASSERT_EQ(broyden.status, RealtimeStatus::Converged);
  const double root = 1.1745594102929802;  // z^2 + z^3 = 3
  EXPECT_NEAR(fixed.z[0], root, 1e-12);
  EXPECT_NEAR(broyden.z[0], root, 1e-12);
  EXPECT_EQ(broyden.z[1], 0.3 + 0.1);  // the Taylor step only: dz/dq has no z1 component
  EXPECT_LT(broyden.history.size() + 3, fixed.history.size());
}
