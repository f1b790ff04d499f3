// The multiplier estimate (5.12), (5.18f) of Algorithm 1 against a direct transcription of the
// iteration (Taylor step, then z -= dz/dq g_a and mu -= dmu/dq g_a at every step): the in-place
// update forms the rows no criterion reads once at the end and the inequality rows at every step.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <limits>

#include "gnc/sensitivity/realtime_update.hpp"

using namespace gnc::sensitivity;

namespace {

// g0 = z0^2 + z1 - p0 (equality), g1 = z1 - 0.5 z0^3 - p1 (active inequality <= 0).
struct TwoConstraints : ConstraintFunction {
  void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    g.resize(2);
    g[0] = z[0] * z[0] + z[1] - p[0];
    g[1] = z[1] - 0.5 * z[0] * z[0] * z[0] - p[1];
  }
};

// Solution at p0 = (2, 0.5): z = (1, 1). Jacobian [[2, 1], [-1.5, 1]]; dz/dq is its inverse, so
// g_a dz/dq = I (sensitivity_data.hpp); dz/dp = dz/dq (g is -I in p). The multiplier data are
// arbitrary full matrices: the test is about how they are applied.
SensitivityData data(double mu_inequality) {
  SensitivityData d;
  d.z0 = Eigen::Vector2d(1.0, 1.0);
  d.p0 = Eigen::Vector2d(2.0, 0.5);
  Eigen::Matrix2d J;
  J << 2.0, 1.0, -1.5, 1.0;
  d.dzdq = J.inverse();
  d.dzdp = d.dzdq;
  d.z_offset = d.z0 - d.dzdp * d.p0;
  d.mu0 = Eigen::Vector2d(0.7, mu_inequality);
  d.dmudp.resize(2, 2);
  d.dmudp << 0.3, -0.2, 0.1, 0.4;
  d.dmudq.resize(2, 2);
  d.dmudq << 1.5, -0.5, -0.25, -2.0;
  d.active_constraints = {0, 1};
  d.n_eq = 1;
  d.z_lower = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  d.z_upper = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  d.nx = 0;
  d.defects_per_state = 0;
  return d;
}

struct Direct {
  Eigen::VectorXd z, mu;
  int steps = 0;
};

// Algorithm 1 with the fixed matrix (5.17), stopped after `steps` corrector steps or at the
// first iterate with max |g_a| <= tolerance or a negative inequality multiplier.
Direct direct(const SensitivityData& d, const Eigen::VectorXd& p, int max_steps, double tolerance) {
  Direct r;
  r.z = d.z0 + d.dzdp * (p - d.p0);
  r.mu = d.mu0 + d.dmudp * (p - d.p0);
  Eigen::VectorXd g;
  for (;;) {
    TwoConstraints{}.evaluate(r.z, p, g);
    if (g.cwiseAbs().maxCoeff() <= tolerance || r.mu[1] < 0.0 || r.steps == max_steps) return r;
    r.z -= d.dzdq * g;
    r.mu -= d.dmudq * g;
    ++r.steps;
  }
}

RealtimeOptions fixed_matrix() {
  RealtimeOptions o;
  o.broyden = false;
  o.check_contraction = false;
  return o;
}

}  // namespace

TEST(MultiplierEstimate, EqualsTheStepByStepUpdateWhenConverged) {
  const SensitivityData d = data(5.0);
  const Eigen::VectorXd p = Eigen::Vector2d(2.3, 0.42);
  const RealtimeResult r = realtime_update(d, TwoConstraints{}, p, fixed_matrix());
  ASSERT_EQ(r.status, RealtimeStatus::Converged);
  const Direct e = direct(d, p, 100, fixed_matrix().tolerance);
  ASSERT_GE(e.steps, 3);  // several steps: the sum differs from a single correction
  ASSERT_EQ(static_cast<int>(r.history.size()), e.steps + 1);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(r.z[i], e.z[i]);
    EXPECT_NEAR(r.mu[i], e.mu[i], 1e-14 * std::fabs(e.mu[i]));
  }
}

TEST(MultiplierEstimate, EqualsTheStepByStepUpdateAtTheIterationLimit) {
  const SensitivityData d = data(5.0);
  const Eigen::VectorXd p = Eigen::Vector2d(2.3, 0.42);
  RealtimeOptions o = fixed_matrix();
  o.max_iterations = 3;  // iterates 1..3: two corrector steps
  const RealtimeResult r = realtime_update(d, TwoConstraints{}, p, o);
  ASSERT_EQ(r.status, RealtimeStatus::IterationLimit);
  const Direct e = direct(d, p, 2, 0.0);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.mu[i], e.mu[i], 1e-14 * std::fabs(e.mu[i]));
}

TEST(MultiplierEstimate, InequalityTurningNegativeAfterAStepDeactivates) {
  // mu1 after the Taylor step is positive; the first corrector step makes it negative.
  const Eigen::VectorXd p = Eigen::Vector2d(2.3, 0.42);
  const double far = 100.0;  // mu1 stays positive: the direct iteration does not stop
  const Direct taylor = direct(data(far), p, 0, 0.0);
  const Direct one = direct(data(far), p, 1, 0.0);
  ASSERT_GT(taylor.mu[1], one.mu[1]);
  const SensitivityData d = data(far - 0.5 * (taylor.mu[1] + one.mu[1]));  // zero between the two
  const RealtimeResult r = realtime_update(d, TwoConstraints{}, p, fixed_matrix());
  ASSERT_EQ(r.status, RealtimeStatus::Deactivated);
  EXPECT_EQ(r.culprit, 1);
  EXPECT_EQ(r.history.size(), 2u);  // stopped at the iterate after the first step
  const Direct e = direct(d, p, 100, 0.0);
  EXPECT_EQ(e.steps, 1);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.mu[i], e.mu[i], 1e-14 * std::fabs(e.mu[i]));
  EXPECT_LT(r.mu[1], 0.0);
}
