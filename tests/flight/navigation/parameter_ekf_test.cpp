#include "gnc/navigation/parameter_ekf.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "gnc/random/random_source.hpp"

using gnc::navigation::ParameterEkf;
using gnc::navigation::ParameterEkfConfig;

namespace {
// A drag pulse shaped like an entry: model accelerations rise and fall over 200 s at 10 Hz.
double model_drag(int k) {
  const double t = 0.1 * k;
  return 60.0 * std::exp(-std::pow((t - 100.0) / 35.0, 2)) + 0.1;
}
}  // namespace

// True factors kL = 0.92, kD = 1.07, km = 1: the observable ratios converge to the truth
// within the noise-limited accuracy.
TEST(ParameterEkf, ConvergesToTrueRatios) {
  ParameterEkfConfig c;
  c.measurement_noise_mps2 = 0.05;
  ParameterEkf ekf(c);
  gnc::random::RandomSource rng(3);
  const double kL = 0.92, kD = 1.07, lod = 0.2;
  for (int k = 0; k < 2000; ++k) {
    const double D = model_drag(k), L = lod * D;
    // Drawn in their own statements: the order of evaluation of function arguments is
    // unspecified (GCC and clang differ), and this realisation is the one checked below.
    const double drag_noise = rng.normal(0.05);
    const double lift_noise = rng.normal(0.05);
    ekf.update(kL * L + lift_noise, kD * D + drag_noise, L, D);
  }
  EXPECT_NEAR(ekf.lift_factor() / ekf.mass_factor(), kL, 2e-3);
  EXPECT_NEAR(ekf.drag_factor() / ekf.mass_factor(), kD, 2e-3);
  const Eigen::Matrix3d& P = ekf.covariance();
  EXPECT_TRUE(P.isApprox(P.transpose(), 1e-12));
  EXPECT_GT(P.diagonal().minCoeff(), 0.0);
}

// Without signal the filter only predicts: the estimate stays put, the variance grows by the
// process noise per call.
TEST(ParameterEkf, NoUpdateBelowDragThreshold) {
  ParameterEkfConfig c;
  ParameterEkf ekf(c);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(ekf.update(0.01, 0.05, 0.02, 0.1));
  EXPECT_DOUBLE_EQ(ekf.drag_factor(), 1.0);
  EXPECT_NEAR(ekf.covariance()(1, 1), c.initial_variance + 10 * c.process_noise, 1e-15);
}

// Against an independent reference: the first update is linear about p0 = (1, 1, 1), so its
// result equals the information-form (least-squares) solution
//   p = p0 + (P0^-1 + H' R^-1 H)^-1 H' R^-1 (z - h(p0)).
TEST(ParameterEkf, FirstUpdateEqualsInformationFormSolution) {
  ParameterEkfConfig c;
  c.process_noise = 0.0;
  c.initial_variance = 0.04;
  c.measurement_noise_mps2 = 0.5;
  ParameterEkf ekf(c);
  const double D = 20.0, L = 4.0, Dm = 21.0, Lm = 3.7;
  ekf.update(Lm, Dm, L, D);
  Eigen::Matrix<double, 2, 3> H;
  H << L, 0, -L, 0, D, -D;
  const Eigen::Vector2d y(Lm - L, Dm - D);
  const Eigen::Matrix3d info = Eigen::Matrix3d::Identity() / 0.04 + H.transpose() * H / 0.25;
  const Eigen::Vector3d p = Eigen::Vector3d::Ones() + info.inverse() * H.transpose() * y / 0.25;
  EXPECT_NEAR(ekf.lift_factor(), p[0], 1e-12);
  EXPECT_NEAR(ekf.drag_factor(), p[1], 1e-12);
  EXPECT_NEAR(ekf.mass_factor(), p[2], 1e-12);
  EXPECT_TRUE(ekf.covariance().isApprox(info.inverse(), 1e-10));
}
