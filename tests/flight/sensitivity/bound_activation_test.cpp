// Bound activation in Algorithm 1 (SensitivityData::activations): a state bound violated by
// the Taylor step is made active with the augmented sensitivities instead of ending the
// corrector. Reference: the analytic solution of the problem with the bound active.
//   min 1/2 |z|^2  s.t.  g(z, p) = z0 + z1 + z2 + 0.1 z0^2 - p = 0,   z0 <= b
// With z0 = b active: z1 = z2 = (p - b - 0.1 b^2) / 2.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>

#include "gnc/sensitivity/realtime_update.hpp"

using namespace gnc::sensitivity;

namespace {

constexpr double kBound = 1.2;

struct Quadratic : ConstraintFunction {
  void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    g.resize(1);
    g[0] = z[0] + z[1] + z[2] + 0.1 * z[0] * z[0] - p[0];
  }
};

Eigen::RowVector3d gradient(const Eigen::Vector3d& z) { return {1.0 + 0.2 * z[0], 1.0, 1.0}; }

// KKT matrix (5.8) at (z, mu) with the rows G (active constraint gradients).
Eigen::MatrixXd kkt(double mu, const Eigen::MatrixXd& G) {
  const int na = static_cast<int>(G.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 + na, 3 + na);
  K.topLeftCorner(3, 3) = Eigen::Matrix3d::Identity();
  K(0, 0) += 0.2 * mu;  // Hessian of mu g
  K.topRightCorner(3, na) = G.transpose();
  K.bottomLeftCorner(na, 3) = G;
  return K;
}

// The solution at p without the bound, by Newton's method on the KKT conditions.
void solve(double p, Eigen::Vector3d& z, double& mu) {
  z.setConstant(1.0);
  mu = -1.0;
  for (int k = 0; k < 30; ++k) {
    Eigen::Vector4d F;
    F.head<3>() = z + mu * gradient(z).transpose();
    F[3] = z[0] + z[1] + z[2] + 0.1 * z[0] * z[0] - p;
    const Eigen::Vector4d step = kkt(mu, gradient(z)).lu().solve(-F);
    z += step.head<3>();
    mu += step[3];
  }
}

SensitivityData data(bool with_activation) {
  const double p0 = 3.0;
  Eigen::Vector3d z;
  double mu = 0.0;
  solve(p0, z, mu);
  SensitivityData d;
  d.z0 = z;
  d.p0 = Eigen::VectorXd::Constant(1, p0);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4);
  rhs[3] = 1.0;  // g_a - q = 0, and dg/dp = -1: dz/dq = dz/dp
  const Eigen::VectorXd col = kkt(mu, gradient(z)).lu().solve(rhs);
  d.dzdq = col.head(3);
  d.dzdp = d.dzdq;
  d.z_offset = d.z0 - d.dzdp * d.p0;
  d.active_constraints = {0};
  d.n_eq = 1;
  d.z_lower = Eigen::VectorXd::Constant(3, -std::numeric_limits<double>::infinity());
  d.z_upper = Eigen::VectorXd::Constant(3, std::numeric_limits<double>::infinity());
  d.z_upper[0] = kBound;
  if (with_activation) {  // the bound's column of dz/dq with the augmented active set
    Eigen::MatrixXd G(2, 3);
    G.row(0) = gradient(z);
    G.row(1) << 1.0, 0.0, 0.0;
    Eigen::VectorXd r2 = Eigen::VectorXd::Zero(5);
    r2[4] = 1.0;
    BoundActivation a;
    a.bound = {0, true, kBound};
    a.direction = kkt(mu, G).lu().solve(r2).head(3);
    d.activations.push_back(a);
  }
  return d;
}

}  // namespace

TEST(BoundActivation, ViolatedStateBoundBecomesActiveAndMatchesTheAnalyticSolution) {
  const SensitivityData d = data(true);
  ASSERT_LT(d.z0[0], kBound);  // inactive at p0
  EXPECT_NEAR(d.activations[0].direction[0], 1.0, 1e-12);
  for (double p : {3.4, 3.8, 4.5}) {
    const Eigen::VectorXd pv = Eigen::VectorXd::Constant(1, p);
    ASSERT_GT((d.z0 + d.dzdp * (pv - d.p0))[0], kBound);  // the Taylor step violates the bound
    const RealtimeResult r = realtime_update(d, Quadratic{}, pv, RealtimeOptions{});
    ASSERT_EQ(r.status, RealtimeStatus::Converged) << p;
    ASSERT_EQ(r.activated, std::vector<int>{0});
    const double rest = (p - kBound - 0.1 * kBound * kBound) / 2.0;
    EXPECT_NEAR(r.z[0], kBound, 1e-12);
    EXPECT_NEAR(r.z[1], rest, 1e-6);
    EXPECT_NEAR(r.z[2], rest, 1e-6);
  }
}

TEST(BoundActivation, WithoutActivationDataOrWhenOffTheCorrectorStops) {
  const Eigen::VectorXd pv = Eigen::VectorXd::Constant(1, 3.8);
  const RealtimeResult a = realtime_update(data(false), Quadratic{}, pv, RealtimeOptions{});
  EXPECT_EQ(a.status, RealtimeStatus::ActiveSetChanged);
  EXPECT_EQ(a.culprit, 0);
  EXPECT_TRUE(a.culprit_is_variable);
  RealtimeOptions off;
  off.activate_bounds = false;
  const RealtimeResult b = realtime_update(data(true), Quadratic{}, pv, off);
  EXPECT_EQ(b.status, RealtimeStatus::ActiveSetChanged);
  EXPECT_TRUE(b.activated.empty());
}

TEST(BoundActivation, InsideTheBoundNothingIsActivated) {
  const Eigen::VectorXd pv = Eigen::VectorXd::Constant(1, 3.1);
  const RealtimeResult r = realtime_update(data(true), Quadratic{}, pv, RealtimeOptions{});
  ASSERT_EQ(r.status, RealtimeStatus::Converged);
  EXPECT_TRUE(r.activated.empty());
  EXPECT_LT(r.z[0], kBound);
}
