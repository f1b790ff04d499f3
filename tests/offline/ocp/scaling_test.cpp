// Appendix F scale factors from a start value.
#include "gnc/ocp/scaling.hpp"

#include <gtest/gtest.h>

#include "gnc/rocket_car/rocket_car.hpp"

using namespace gnc;

TEST(Scaling, FactorsFollowAppendixF) {
  sensitivity::Layout L;
  L.nx = 2;
  L.nu = 1;
  L.n_initial = 2;
  L.n_final = 2;
  L.tau = sensitivity::equidistant_grid(5);
  L.nodes = sensitivity::shooting_nodes(5, 4);
  const sensitivity::Transcription<rocket_car::RocketCar> tr(rocket_car::RocketCar{}, L);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(L.nz());
  for (int i = 0; i < 5; ++i) {
    z[L.u(i, 0)] = 0.5 - 0.5 * i;       // max |u| = 1.5
    z[L.x(i, 0)] = 0.25 * i;            // max |r| = 1
    z[L.x(i, 1)] = (i == 2) ? -4.0 : 0;  // max |v| = 4
  }
  const Eigen::VectorXd p = rocket_car::nominal_parameters();
  const ocp::Scaling s = ocp::compute_scaling(tr, z, p, 2.0);
  EXPECT_DOUBLE_EQ(s.a[L.u(3, 0)], 2.0 / 1.5);
  EXPECT_DOUBLE_EQ(s.a[L.x(0, 0)], 2.0);      // (F.4): one factor per state dimension
  EXPECT_DOUBLE_EQ(s.a[L.x(4, 1)], 0.5);
  EXPECT_DOUBLE_EQ(s.b[L.defect(2, 1)], 0.5);  // defects with the state factors
  EXPECT_DOUBLE_EQ(s.b[L.final(0)], 2.0);
  EXPECT_DOUBLE_EQ(s.alpha, 2.0 / std::fabs(tr.objective(z, p)));  // (F.9)
  z.setZero();
  EXPECT_DOUBLE_EQ(ocp::compute_scaling(tr, z, p, 2.0).a[L.x(0, 1)], 1.0);  // all zero: 1
}
