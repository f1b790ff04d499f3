// The transcription against analytic solutions: with e = c_D = 0 the rocket car is a double
// integrator; with linear controls its states are cubic polynomials, which RK4 integrates
// exactly, and the objective int u^2 is a quadratic, which the RK4 quadrature (Simpson)
// integrates exactly.
#include "gnc/sensitivity/transcription.hpp"

#include <gtest/gtest.h>

#include "gnc/rocket_car/rocket_car.hpp"

using namespace gnc;

namespace {

sensitivity::Layout layout(std::vector<double> tau, int arcs) {
  sensitivity::Layout L;
  L.nx = 2;
  L.nu = 1;
  L.n_initial = 2;
  L.n_final = 2;
  L.tau = std::move(tau);
  L.nodes = sensitivity::shooting_nodes(static_cast<int>(L.tau.size()), arcs);
  return L;
}

// u(tau) = a + b tau on [0, 1], duration T, r(0) = r0, v(0) = v0: r' = T v, v' = T u.
struct Exact {
  double a = 0.7, b = -1.9, T = 3.0, r0 = 0.2, v0 = -0.1;
  double v(double t) const { return v0 + T * (a * t + 0.5 * b * t * t); }
  double r(double t) const { return r0 + T * (v0 * t + T * (0.5 * a * t * t + b * t * t * t / 6.0)); }
  double J() const { return T * (a * a + a * b + b * b / 3.0); }  // T int (a + b t)^2
};

}  // namespace

TEST(Transcription, Rk4IsExactForTheDoubleIntegratorOnANonUniformGrid) {
  const Exact ex;
  const std::vector<double> tau = {0.0, 0.05, 0.2, 0.45, 0.5, 0.8, 1.0};
  for (int arcs : {1, 2, 6}) {
    const sensitivity::Layout L = layout(tau, arcs);
    ASSERT_EQ(L.validate(), "");
    Eigen::VectorXd p = rocket_car::nominal_parameters();
    p[rocket_car::kE] = 0.0;
    p[rocket_car::kCd] = 0.0;
    p[rocket_car::kRs] = ex.r0;
    p[rocket_car::kVs] = ex.v0;
    p[rocket_car::kRf] = ex.r(1.0);
    p[rocket_car::kVf] = ex.v(1.0);
    Eigen::VectorXd z(L.nz());
    for (int i = 0; i < L.lu(); ++i) z[L.u(i, 0)] = ex.a + ex.b * tau[i];
    for (int k = 0; k < L.lx(); ++k) {
      z[L.x(k, 0)] = ex.r(tau[L.nodes[k]]);
      z[L.x(k, 1)] = ex.v(tau[L.nodes[k]]);
    }
    const sensitivity::Transcription<rocket_car::RocketCar> tr(rocket_car::RocketCar{}, L);
    Eigen::VectorXd g;
    tr.evaluate(z, p, g);
    EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-14) << "arcs " << arcs;  // defects and boundary conditions
    EXPECT_NEAR(tr.objective(z, p), ex.J(), 1e-14);
    const Eigen::MatrixXd X = tr.integrated_states(z, p);
    for (int i = 0; i < L.lu(); ++i) {
      EXPECT_NEAR(X(i, 0), ex.r(tau[i]), 1e-14);
      EXPECT_NEAR(X(i, 1), ex.v(tau[i]), 1e-14);
    }
  }
}

TEST(Transcription, DefectIsIntegratedMinusNodeState) {
  const sensitivity::Layout L = layout(sensitivity::equidistant_grid(5), 2);
  const sensitivity::Transcription<rocket_car::RocketCar> tr(rocket_car::RocketCar{}, L);
  const Eigen::VectorXd p = rocket_car::nominal_parameters();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(L.nz());
  z[L.x(1, 1)] = 0.25;  // a node state off the (resting) trajectory
  Eigen::VectorXd g;
  tr.evaluate(z, p, g);
  EXPECT_DOUBLE_EQ(g[L.defect(0, 1)], -0.25);  // (E.4)
  EXPECT_GT(g[L.defect(1, 0)], 0.0);           // arc 2 starts moving from v = 0.25
  EXPECT_GT(g[L.defect(1, 1)], 0.0);
  EXPECT_LT(g[L.defect(1, 1)], 0.25);          // drag slows the car down
}
