#include "gnc/sim/cvode_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

using gnc::sim::CvodeIntegrator;
using gnc::sim::CvodeTolerances;

namespace {
CvodeTolerances tolerances(int n, double rtol, double atol) {
  CvodeTolerances t;
  t.rtol = rtol;
  t.atol = Eigen::VectorXd::Constant(n, atol);
  return t;
}
}  // namespace

// Harmonic oscillator x'' = -w^2 x: the exact solution is a cosine.
TEST(CvodeIntegrator, HarmonicOscillatorMatchesAnalyticSolution) {
  const double w = 2.0;
  CvodeIntegrator ode(2, [w](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx[0] = x[1];
    dx[1] = -w * w * x[0];
  }, tolerances(2, 1e-11, 1e-13));
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  ode.reset(0.0, x0);
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.1 * k;
    ode.advance_to(t);
    ASSERT_DOUBLE_EQ(ode.time(), t);
    EXPECT_NEAR(ode.state()[0], std::cos(w * t), 1e-8);
    EXPECT_NEAR(ode.state()[1], -w * std::sin(w * t), 2e-8);
  }
}

// A right-hand side with a jump at t = 1 (held command): re-initialising at the jump gives the
// exact piecewise solution x = t for t < 1 and x = 1 + 3 (t - 1) after.
TEST(CvodeIntegrator, ResetAtDiscontinuityIsExact) {
  double slope = 1.0;
  CvodeIntegrator ode(1, [&slope](double, const Eigen::VectorXd&, Eigen::VectorXd& dx) {
    dx[0] = slope;
  }, tolerances(1, 1e-10, 1e-12));
  ode.reset(0.0, Eigen::VectorXd::Zero(1));
  ode.advance_to(1.0);
  EXPECT_NEAR(ode.state()[0], 1.0, 1e-12);
  slope = 3.0;
  ode.reset(1.0, ode.state());
  ode.advance_to(2.0);
  EXPECT_NEAR(ode.state()[0], 4.0, 1e-11);
}

TEST(CvodeIntegrator, NonFiniteRightHandSideIsReported) {
  CvodeIntegrator ode(1, [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dx) {
    dx[0] = t > 0.5 ? std::nan("") : 1.0;
  }, tolerances(1, 1e-8, 1e-10));
  ode.reset(0.0, Eigen::VectorXd::Zero(1));
  EXPECT_THROW(ode.advance_to(1.0), std::runtime_error);
}
