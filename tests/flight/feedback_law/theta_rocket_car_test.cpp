// Theta (Algorithm 3) on the rocket-car catalog against re-solved NLPs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gnc/feedback_law/host_clock.hpp"
#include "gnc/feedback_law/theta.hpp"
#include "gnc/rocket_car/study.hpp"
#include "rocket_car_fixture.hpp"

using namespace gnc::feedback_law;
using gnc::rocket_car::kCd;
using gnc::rocket_car::kE;
using gnc::rocket_car::kRf;
using gnc::rocket_car::kRs;
using gnc::rocket_car::kVs;

namespace {

ThetaOptions tight() {
  ThetaOptions o;
  o.realtime.tolerance = 1e-12;
  return o;
}

// Optimal z of the sub-problem at p, re-solved with Ipopt on the catalog's grid.
Eigen::VectorXd resolve(const Catalog& c, const Eigen::VectorXd& p) {
  return gnc::rocket_car::solve(c.layout.lu(), c.layout.arcs(), p).solution.z;
}

// Least-squares slope of log(error) against log(magnitude).
double loglog_slope(const std::vector<double>& h, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(h.size());
  for (size_t i = 0; i < h.size(); ++i) {
    const double x = std::log(h[i]), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST(ThetaRocketCar, AtAReferenceParameterReturnsItsSolution) {
  const Catalog& c = test::rocket_car();
  const auto g = gnc::feedback_analysis::rocket_car_constraints(c);
  Theta theta(c, g, tight());
  for (int i = 0; i < c.lp(); ++i) {
    const ThetaResult& r = theta.update(c.references[i].data.p0);
    ASSERT_TRUE(r.valid) << i << ": " << r.reason;
    EXPECT_EQ(r.reference.lower, i);
    EXPECT_FALSE(r.interpolated);
    EXPECT_EQ(r.iterations, 0);
    for (Eigen::Index k = 0; k < r.z().size(); ++k) ASSERT_EQ(r.z()[k], c.references[i].data.z0[k]) << i << " " << k;
  }
}

TEST(ThetaRocketCar, ErrorAgainstTheResolvedNlpShrinksQuadratically) {
  const Catalog& c = test::rocket_car();
  const auto g = gnc::feedback_analysis::rocket_car_constraints(c);
  Theta theta(c, g, tight());
  const int ref = 2;
  for (int dir : {kE, kCd, kRs, kVs, kRf}) {
    std::vector<double> h, e;
    for (double m : {2e-2, 1e-2, 5e-3, 2.5e-3}) {
      Eigen::VectorXd p = c.references[ref].data.p0;
      p[dir] += m;
      const ThetaResult& r = theta.update(p);
      ASSERT_TRUE(r.valid) << dir << " " << m << ": " << r.reason;
      ASSERT_EQ(r.reference.lower, ref);
      ASSERT_FALSE(r.interpolated);
      h.push_back(m);
      e.push_back((r.z() - resolve(c, p)).cwiseAbs().maxCoeff());
    }
    const double slope = loglog_slope(h, e);
    EXPECT_NEAR(slope, 2.0, 0.25) << gnc::rocket_car::parameter_name(dir) << ": errors " << e[0] << " ... " << e[3];
  }
}

TEST(ThetaRocketCar, BetweenReferencesTheNominalCorrectedInterpolationIsMostAccurate) {
  const Catalog& c = test::rocket_car();
  Catalog plain = c;  // without the nominal solution: the reference solutions are interpolated
  plain.nominal_tau.clear();
  plain.nominal_u.resize(0, 0);
  plain.nominal_x.resize(0, 0);
  const auto g = gnc::feedback_analysis::rocket_car_constraints(c);
  ThetaOptions off = tight();
  off.interpolate = false;
  Theta nominal(c, g, tight()), lerp(plain, g, tight()), nearest(c, g, off);
  double worst[3] = {0, 0, 0};
  for (int k = 1; k < 20; ++k) {
    if (k % 4 == 0) continue;  // a reference
    Eigen::VectorXd p = c.dense_p.col(k);  // on the nominal trajectory between references
    p[kCd] += 1e-3;
    const Eigen::VectorXd z = resolve(c, p);
    Theta* thetas[3] = {&nominal, &lerp, &nearest};
    for (int m = 0; m < 3; ++m) {
      const ThetaResult& r = thetas[m]->update(p);
      ASSERT_TRUE(r.valid) << k << " " << m << ": " << r.reason;
      EXPECT_EQ(r.reference.dense, k);
      EXPECT_EQ(r.interpolated, m < 2);
      worst[m] = std::max(worst[m], (r.z() - z).cwiseAbs().maxCoeff());
    }
  }
  std::printf("max error against the re-solved NLP: nominal-corrected %.3e, interpolated %.3e, nearest %.3e\n",
              worst[0], worst[1], worst[2]);
  EXPECT_LT(worst[0], 0.25 * worst[1]);
  EXPECT_LT(worst[0], 0.25 * worst[2]);
}

TEST(ThetaRocketCar, FailuresAreNeverValid) {
  const Catalog& c = test::rocket_car();
  const auto g = gnc::feedback_analysis::rocket_car_constraints(c);
  Theta theta(c, g, tight());
  Eigen::VectorXd p = c.references[0].data.p0;
  p[kVs] += 4.0;  // far outside the convergence neighbourhood
  const ThetaResult& r = theta.update(p);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.status, gnc::sensitivity::RealtimeStatus::Converged);
  ThetaOptions few = tight();
  few.realtime.max_iterations = 1;
  Theta one(c, g, few);
  p = c.references[0].data.p0;
  p[kRs] += 0.01;
  EXPECT_EQ(one.update(p).status, gnc::sensitivity::RealtimeStatus::IterationLimit);
  EXPECT_FALSE(one.update(p).valid);
  EXPECT_FALSE(theta.update(Eigen::VectorXd::Zero(2)).valid);  // wrong size
  EXPECT_EQ(theta.update(Eigen::VectorXd::Zero(2)).status, gnc::sensitivity::RealtimeStatus::BadInput);
}

TEST(ThetaRocketCar, TimingBreakdownAddsUp) {
  const Catalog& c = test::rocket_car();
  const auto g = gnc::feedback_analysis::rocket_car_constraints(c);
  Theta theta(c, g, tight());
  Eigen::VectorXd p = c.dense_p.col(5);
  p[kRs] += 0.01;
  const ThetaResult& r = theta.update(p, host_clock());
  ASSERT_TRUE(r.valid) << r.reason;
  const ThetaTimings& t = r.timings;
  EXPECT_GT(t.total, 0.0);
  EXPECT_GT(t.constraints, 0.0);
  const double parts = t.nearest_search + t.interpolation + t.p_step + t.q_step + t.constraints;
  EXPECT_LE(parts, t.total * (1 + 1e-9));
  // No lower bound on parts / total: the rest is host time between the parts, and a preempted
  // process (a loaded CI machine: 2.8e-5 of 3.8e-5 s measured once) makes any fraction flaky.
  for (double part : {t.nearest_search, t.interpolation, t.p_step, t.q_step, t.constraints}) EXPECT_GE(part, 0.0);
}
