// G(z, p) of the entry transcription integrates the states without the Lagrange quadrature
// (sensitivity::rk4_state_step): against the step with the quadrature (rk4_step, the
// objective's path), bit for bit, on single steps and on the defects of a whole transcription.
// Its path constraints come from the first stage of each step (TimeProblem::dynamics_path):
// against dynamics() and path() called separately, and against path() at every grid point of
// the integrated trajectory, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "entry_model_fixture.hpp"
#include "gnc/entry/parameters.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace ge = gnc::entry;
namespace gs = gnc::sensitivity;

namespace {

double draw(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// A state along the entry (altitude 15-120 km, 500-5600 m/s, any angles).
void random_state(std::mt19937_64& rng, double* x) {
  x[ge::kXH] = draw(rng, 15e3, 120e3);
  x[ge::kXLon] = draw(rng, -0.2, 0.2);
  x[ge::kXLat] = draw(rng, -0.6, 0.6);
  x[ge::kXV] = draw(rng, 500.0, 5600.0);
  x[ge::kXGamma] = draw(rng, -0.3, 0.05);
  x[ge::kXChi] = draw(rng, 0.0, 6.2);
  x[ge::kXSigma] = draw(rng, -3.0, 3.0);
}

Eigen::VectorXd parameters(std::mt19937_64& rng) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(ge::kNumParams);
  p[ge::kDL] = draw(rng, -0.1, 0.1);
  p[ge::kDD] = draw(rng, -0.1, 0.1);
  p[ge::kDM] = draw(rng, -50.0, 50.0);
  return p;
}

struct Case {
  gs::Layout L;
  Eigen::VectorXd z, p;
};

// A 5-arc transcription of 20 steps with random nodes, controls and parameters.
Case random_case(unsigned seed) {
  const ge::TimeProblem pb = entry_test::time_problem();
  Case c;
  gs::Layout& L = c.L;
  L.nx = pb.nx;
  L.nu = pb.nu;
  L.nc = pb.nc;
  L.n_initial = pb.n_initial;
  L.n_final = pb.n_final;
  L.free_duration = true;
  L.tau = gs::equidistant_grid(21);
  L.nodes = gs::shooting_nodes(21, 5);
  std::mt19937_64 rng(seed);
  c.z.resize(L.nz());
  for (int k = 0; k < L.lx(); ++k) {
    double x[7];
    random_state(rng, x);
    for (int j = 0; j < 7; ++j) c.z[L.x(k, j)] = x[j];
  }
  for (int i = 0; i < L.lu(); ++i) c.z[L.u(i, 0)] = draw(rng, -0.02, 0.02);
  c.z[L.td()] = 250.0;
  c.p = parameters(rng);
  return c;
}

}  // namespace

TEST(EntryConstraints, StateStepEqualsTheStepWithQuadratureBitForBit) {
  const ge::TimeProblem pb = entry_test::time_problem();
  std::mt19937_64 rng(7);
  for (int n = 0; n < 500; ++n) {
    double x[7], a[7], b[7];
    random_state(rng, x);
    const double u0 = draw(rng, -0.3, 0.3), u1 = draw(rng, -0.3, 0.3), td = draw(rng, 100.0, 400.0);
    const double h = draw(rng, 1e-3, 0.05);
    const Eigen::VectorXd p = parameters(rng);
    double q = 0.0;
    gs::rk4_step(pb, x, &u0, &u1, p.data(), td, h, a, q);
    gs::rk4_state_step(pb, x, &u0, &u1, p.data(), td, h, b);
    for (int j = 0; j < 7; ++j) ASSERT_EQ(a[j], b[j]) << "state " << j << ", draw " << n;
    EXPECT_GT(q, 0.0);  // the quadrature was there to leave out
  }
}

TEST(EntryConstraints, DefectsEqualTheIntegrationWithQuadrature) {
  const ge::TimeProblem pb = entry_test::time_problem();
  const Case c = random_case(11);
  const gs::Layout& L = c.L;
  ASSERT_EQ(L.validate(), "");
  const gs::Transcription<ge::TimeProblem> tr(pb, L);
  const Eigen::VectorXd& z = c.z;
  const Eigen::VectorXd& p = c.p;
  Eigen::VectorXd g;
  tr.evaluate(z, p, g);
  for (int k = 0; k < L.arcs(); ++k) {  // the arc's end state through rk4_step (with the quadrature)
    double x[7], xn[7], q = 0.0;
    for (int j = 0; j < 7; ++j) x[j] = z[L.x(k, j)];
    for (int i = L.nodes[k]; i < L.nodes[k + 1]; ++i) {
      const double u0 = z[L.u(i, 0)], u1 = z[L.u(i + 1, 0)];
      gs::rk4_step(pb, x, &u0, &u1, p.data(), z[L.td()], L.tau[i + 1] - L.tau[i], xn, q);
      for (int j = 0; j < 7; ++j) x[j] = xn[j];
    }
    for (int j = 0; j < 7; ++j) EXPECT_EQ(g[L.defect(k, j)], x[j] - z[L.x(k + 1, j)]) << "arc " << k << " state " << j;
  }
}

TEST(EntryConstraints, DynamicsPathEqualsDynamicsAndPathBitForBit) {
  const ge::TimeProblem pb = entry_test::time_problem();
  std::mt19937_64 rng(5);
  for (int n = 0; n < 2000; ++n) {
    double x[7], f[7], fs[7], c[3], cs[3];
    random_state(rng, x);
    const double u = draw(rng, -0.3, 0.3);
    const Eigen::VectorXd p = parameters(rng);
    pb.dynamics_path(x, &u, p.data(), f, c);
    pb.dynamics(x, &u, p.data(), fs);
    pb.path(x, &u, p.data(), cs);
    for (int j = 0; j < 7; ++j) ASSERT_EQ(f[j], fs[j]) << "rate " << j << ", draw " << n;
    for (int j = 0; j < 3; ++j) ASSERT_EQ(c[j], cs[j]) << "path constraint " << j << ", draw " << n;
  }
}

TEST(EntryConstraints, PathConstraintsArePathAtEveryGridPointOfTheIntegration) {
  const ge::TimeProblem pb = entry_test::time_problem();
  const Case c = random_case(13);
  const gs::Layout& L = c.L;
  const gs::Transcription<ge::TimeProblem> tr(pb, L);
  Eigen::VectorXd g;
  tr.evaluate(c.z, c.p, g);
  // x_tilde through rk4_step with the quadrature; every arc starts at its node (E.5 on the grid).
  const Eigen::MatrixXd X = tr.integrated_states(c.z, c.p);
  ASSERT_EQ(X.rows(), L.lu());
  for (int i = 0; i < L.lu(); ++i) {
    double x[7], cs[3];
    for (int j = 0; j < 7; ++j) x[j] = X(i, j);
    const double u = c.z[L.u(i, 0)];
    pb.path(x, &u, c.p.data(), cs);
    for (int j = 0; j < 3; ++j) ASSERT_EQ(g[L.path(i, j)], cs[j]) << "grid point " << i << " constraint " << j;
  }
}
