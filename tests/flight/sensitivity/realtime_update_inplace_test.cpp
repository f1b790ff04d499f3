// The in-place Algorithm 1 (workspace, timings, optional multipliers) against the allocating one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gnc/sensitivity/realtime_update.hpp"

using namespace gnc::sensitivity;

namespace {

struct Sqrt : ConstraintFunction {  // g = z^2 - p, solution sqrt(p)
  void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    g.resize(1);
    g[0] = z[0] * z[0] - p[0];
  }
};

SensitivityData sqrt_data() {
  SensitivityData d;
  d.z0 = Eigen::VectorXd::Constant(1, 1.0);
  d.p0 = Eigen::VectorXd::Constant(1, 1.0);
  d.dzdp = Eigen::MatrixXd::Constant(1, 1, 0.5);
  d.dzdq = Eigen::MatrixXd::Constant(1, 1, 0.5);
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

double ticking_clock(void* ctx) {  // advances by one "second" per reading
  double& t = *static_cast<double*>(ctx);
  t += 1.0;
  return t;
}

}  // namespace

TEST(RealtimeUpdateInPlace, SameResultAsTheAllocatingVariantAndReusable) {
  const SensitivityData d = sqrt_data();
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 1.3);
  const RealtimeResult a = realtime_update(d, Sqrt{}, p, RealtimeOptions{});
  RealtimeResult r;
  RealtimeWorkspace w;
  for (int rep = 0; rep < 2; ++rep) {
    realtime_update(d, Sqrt{}, p, RealtimeOptions{}, r, w);
    ASSERT_EQ(r.status, a.status);
    ASSERT_EQ(r.history.size(), a.history.size());
    EXPECT_EQ(r.z[0], a.z[0]);
    EXPECT_NEAR(r.z[0], std::sqrt(1.3), 1e-6);
  }
}

TEST(RealtimeUpdateInPlace, TaylorStepIsExactAtTheNominalParameter) {
  SensitivityData d = sqrt_data();
  d.z0[0] = 1.0 + 1e-13;  // not representable as z_offset + dzdp p0 after rounding, in general
  d.p0[0] = 1.0 + 3e-13;
  const RealtimeResult r = realtime_update(d, Sqrt{}, d.p0, RealtimeOptions{});
  EXPECT_EQ(r.z[0], d.z0[0]);
}

TEST(RealtimeUpdateInPlace, TimingsAccumulateWithAnInjectedClock) {
  double t = 0.0;
  RealtimeClock clock{&ticking_clock, &t};
  RealtimeTimings tm;
  RealtimeResult r;
  RealtimeWorkspace w;
  RealtimeOptions o;
  o.tolerance = 1e-14;
  o.max_iterations = 3;
  realtime_update(sqrt_data(), Sqrt{}, Eigen::VectorXd::Constant(1, 1.2), o, r, w, &tm, clock);
  ASSERT_EQ(r.status, RealtimeStatus::IterationLimit);
  EXPECT_EQ(tm.p_step, 1.0);       // one interval
  EXPECT_EQ(tm.q_step, 2.0);       // two corrector steps
  EXPECT_EQ(tm.constraints, 3.0);  // three evaluations
}

TEST(RealtimeUpdateInPlace, WithoutMultiplierDataTheDeactivationCheckIsSkipped) {
  SensitivityData d = sqrt_data();
  d.n_eq = 0;  // an active inequality whose multiplier estimate would turn negative
  d.nx = 0;
  d.defects_per_state = 0;
  d.mu0[0] = 0.1;
  d.dmudp(0, 0) = -1.0;
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 1.2);
  EXPECT_EQ(realtime_update(d, Sqrt{}, p, RealtimeOptions{}).status, RealtimeStatus::Deactivated);
  d.mu0.resize(0);
  d.dmudp.resize(0, 0);
  d.dmudq.resize(0, 0);
  const RealtimeResult r = realtime_update(d, Sqrt{}, p, RealtimeOptions{});
  EXPECT_EQ(r.status, RealtimeStatus::Converged);
  EXPECT_EQ(r.mu.size(), 0);
  d.dmudq.resize(1, 1);  // partial multiplier data is refused
  EXPECT_EQ(realtime_update(d, Sqrt{}, p, RealtimeOptions{}).status, RealtimeStatus::BadInput);
}

TEST(RealtimeUpdateInPlace, ConvergedIterateViolatingAnInactiveInequalityIsNotConverged) {
  struct WithInequality : ConstraintFunction {
    void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
      g.resize(2);
      g[0] = 2.0 * z[0] - p[0];  // linear: the Taylor step solves it exactly
      g[1] = z[0] - 1.2;         // inactive at the nominal z = 0.5
    }
  };
  SensitivityData d = sqrt_data();
  d.z0[0] = 0.5;
  d.dzdp(0, 0) = 0.5;
  const RealtimeResult r = realtime_update(d, WithInequality{}, Eigen::VectorXd::Constant(1, 3.0), RealtimeOptions{});
  EXPECT_EQ(r.status, RealtimeStatus::ActiveSetChanged);  // z = 1.5 > 1.2
  EXPECT_EQ(r.culprit, 1);
}
