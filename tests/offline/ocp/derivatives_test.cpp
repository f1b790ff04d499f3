// Exact transcription derivatives (gradient, constraint Jacobian, Lagrangian Hessian, with
// respect to z and p) against central finite differences, and their sparsity patterns.
#include "gnc/ocp/transcription_derivatives.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/rocket_car/rocket_car.hpp"

using namespace gnc;

namespace {

// A problem exercising every part of the transcription: free duration, Mayer term, path
// constraints, parameter-dependent boundary conditions, many elementary functions.
struct Toy {
  static constexpr int nx = 2, nu = 1, np = 2, nc = 1, n_initial = 2, n_final = 1;
  bool free_duration = true;
  template <class T>
  void dynamics(const T* x, const T* u, const T* p, T* f) const {
    using std::cos;
    using std::exp;
    using std::sin;
    f[0] = x[1] * cos(u[0]);
    f[1] = sin(u[0]) - p[0] * x[0] * x[1] + exp(-x[0] * x[0]);
  }
  template <class T>
  T lagrange(const T* x, const T* u, const T* p) const { return u[0] * u[0] + x[0] * x[1] * p[1]; }
  template <class T>
  T mayer(const T* x, const T& td, const T* p) const {
    using std::sqrt;
    return td * td * p[0] + x[0] * x[0] * sqrt(td);
  }
  template <class T>
  void initial(const T* x, const T* p, T* psi) const {
    psi[0] = x[0] - p[1];
    psi[1] = x[1] * x[1] - 0.5 * p[0];
  }
  template <class T>
  void final(const T* x, const T* p, T* psi) const { psi[0] = x[0] * x[0] + x[1] - p[1]; }
  template <class T>
  void path(const T* x, const T* u, const T* p, T* c) const {
    using std::atan2;
    c[0] = x[1] * x[1] + u[0] * p[1] - atan2(x[0], 1.0 + x[1] * x[1]);
  }
  template <class T>
  T duration(const T*) const { return T(1.0); }
};

template <class Problem>
void check(const Problem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& z, const Eigen::VectorXd& p) {
  ASSERT_EQ(L.validate(), "");
  const sensitivity::Transcription<Problem> tr(pb, L);
  const ocp::TranscriptionDerivatives<Problem> d(tr);
  ocp::FirstOrder fo;
  d.first_order(z, p, fo);
  Eigen::VectorXd g;
  tr.evaluate(z, p, g);
  EXPECT_LT((g - fo.g).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(fo.f, tr.objective(z, p), 1e-14);

  const int nz = L.nz(), nv = d.nv();
  Eigen::VectorXd v(nv);
  v << z, p;
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(L.ng(), -1.0, 1.3);
  const double sigma = 0.8, h = 1e-6;
  Eigen::MatrixXd J(L.ng(), nv), H(nv, nv);
  Eigen::VectorXd grad(nv);
  for (int c = 0; c < nv; ++c) {
    Eigen::VectorXd vp = v, vm = v;
    vp[c] += h;
    vm[c] -= h;
    Eigen::VectorXd gp, gm;
    tr.evaluate(vp.head(nz), vp.tail(p.size()), gp);
    tr.evaluate(vm.head(nz), vm.tail(p.size()), gm);
    J.col(c) = (gp - gm) / (2 * h);
    grad[c] = (tr.objective(vp.head(nz), vp.tail(p.size())) - tr.objective(vm.head(nz), vm.tail(p.size()))) / (2 * h);
    ocp::FirstOrder a, b;
    d.first_order(vp.head(nz), vp.tail(p.size()), a);
    d.first_order(vm.head(nz), vm.tail(p.size()), b);
    H.col(c) = (sigma * (a.grad_f - b.grad_f) + (a.jac - b.jac).transpose() * lambda) / (2 * h);
  }
  EXPECT_LT((J - fo.jac).norm(), 1e-7 * J.norm());
  EXPECT_LT((grad - fo.grad_f).norm(), 1e-7 * grad.norm());
  const Eigen::MatrixXd Hx = d.hessian(z, p, sigma, lambda);
  EXPECT_LT((H - Hx).norm(), 1e-7 * H.norm());
  EXPECT_LT((Hx - Hx.transpose()).norm(), 1e-14 * Hx.norm());

  // Every non-zero lies in the structural patterns.
  Eigen::MatrixXd Jz = fo.jac.leftCols(nz);
  for (auto [r, c] : d.jacobian_pattern()) Jz(r, c) = 0.0;
  EXPECT_EQ(Jz.norm(), 0.0);
  Eigen::MatrixXd Hz = Hx.topLeftCorner(nz, nz).triangularView<Eigen::Lower>();
  for (auto [r, c] : d.hessian_pattern()) {
    EXPECT_GE(r, c);
    Hz(r, c) = 0.0;
  }
  EXPECT_EQ(Hz.norm(), 0.0);
}

sensitivity::Layout toy_layout(int arcs) {
  sensitivity::Layout L;
  L.nx = 2;
  L.nu = 1;
  L.nc = 1;
  L.n_initial = 2;
  L.n_final = 1;
  L.free_duration = true;
  L.tau = {0.0, 0.1, 0.25, 0.3, 0.55, 0.7, 0.9, 1.0};  // non-uniform
  L.nodes = sensitivity::shooting_nodes(8, arcs);
  return L;
}

Eigen::VectorXd toy_point(const sensitivity::Layout& L) {
  Eigen::VectorXd z(L.nz());
  for (int i = 0; i < z.size(); ++i) z[i] = 0.3 + 0.5 * std::sin(1.7 * i);
  z[L.td()] = 1.4;
  return z;
}

}  // namespace

class ToyDerivatives : public ::testing::TestWithParam<int> {};

TEST_P(ToyDerivatives, MatchFiniteDifferences) {
  const sensitivity::Layout L = toy_layout(GetParam());
  check(Toy{}, L, toy_point(L), Eigen::Vector2d(0.6, -0.4));
}

INSTANTIATE_TEST_SUITE_P(SingleMultipleFull, ToyDerivatives, ::testing::Values(1, 3, 7));

TEST(RocketCarDerivatives, MatchFiniteDifferencesForAllTranscriptions) {
  for (int arcs : {1, 4, 12}) {
    sensitivity::Layout L;
    L.nx = 2;
    L.nu = 1;
    L.n_initial = 2;
    L.n_final = 2;
    L.tau = sensitivity::equidistant_grid(13);
    L.nodes = sensitivity::shooting_nodes(13, arcs);
    Eigen::VectorXd z(L.nz());
    for (int i = 0; i < z.size(); ++i) z[i] = 0.2 + 0.6 * std::cos(0.9 * i);
    check(rocket_car::RocketCar{}, L, z, rocket_car::nominal_parameters());
  }
}

TEST(RocketCarDerivatives, FullDiscretisationIsSparse) {
  sensitivity::Layout L;
  L.nx = 2;
  L.nu = 1;
  L.n_initial = 2;
  L.n_final = 2;
  L.tau = sensitivity::equidistant_grid(51);
  L.nodes = sensitivity::shooting_nodes(51, 50);
  const sensitivity::Transcription<rocket_car::RocketCar> tr(rocket_car::RocketCar{}, L);
  const ocp::TranscriptionDerivatives<rocket_car::RocketCar> d(tr);
  // Each defect row: x_k (2), u_k, u_k+1 and its own x_k+1 entry.
  EXPECT_EQ(d.jacobian_pattern().size(), static_cast<size_t>(2 * 50 * 5 + 4 * 2));
  // Each arc: the 4x4 block of (u_k, u_k+1, r_k, v_k), 10 lower-triangle entries, overlapping in u.
  EXPECT_LT(d.hessian_pattern().size(), static_cast<size_t>(10 * 50));
}
