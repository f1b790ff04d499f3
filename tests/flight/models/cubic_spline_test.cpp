// Not-a-knot cubic spline: exact reproduction of a cubic, derivatives against finite
// differences, extrapolation policy, input errors, AD evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gnc/models/autodiff.hpp"
#include "gnc/models/cubic_spline.hpp"

namespace gm = gnc::models;

namespace {
double cubic(double x) { return 2.0 - 0.5 * x + 0.3 * x * x - 0.07 * x * x * x; }
double dcubic(double x) { return -0.5 + 0.6 * x - 0.21 * x * x; }
double d2cubic(double x) { return 0.6 - 0.42 * x; }
}  // namespace

TEST(CubicSpline, ReproducesACubicExactlyOnUnevenKnots) {
  const std::vector<double> x = {-2.0, -1.3, 0.0, 0.4, 1.7, 2.0, 3.5, 5.0};
  std::vector<double> y;
  for (double v : x) y.push_back(cubic(v));
  gm::CubicSpline s;
  ASSERT_TRUE(s.fit(x, y, gm::Extrapolation::Linear));
  for (double v = -2.0; v <= 5.0; v += 0.01) {
    const gm::SplineValue<double> e = s.eval(v);
    EXPECT_NEAR(e.f, cubic(v), 1e-12) << v;
    EXPECT_NEAR(e.df, dcubic(v), 1e-12) << v;
    EXPECT_NEAR(e.d2f, d2cubic(v), 1e-11) << v;
  }
}

TEST(CubicSpline, DerivativesMatchFiniteDifferences) {
  std::vector<double> x, y;
  for (int i = 0; i <= 20; ++i) {
    x.push_back(0.3 * i + 0.01 * i * i);
    y.push_back(std::sin(x.back()) * std::exp(-0.1 * x.back()));
  }
  gm::CubicSpline s;
  ASSERT_TRUE(s.fit(x, y, gm::Extrapolation::Linear));
  const double h = 1e-5;
  for (double v = 0.05; v < x.back() - 0.05; v += 0.173) {
    const double t = v - x[s.interval(v)];
    if (t < 1e-3 || x[s.interval(v) + 1] - v < 1e-3) continue;  // the third derivative jumps at knots
    const gm::SplineValue<double> e = s.eval(v);
    EXPECT_NEAR(e.df, (s.value(v + h) - s.value(v - h)) / (2 * h), 1e-8) << v;
    EXPECT_NEAR(e.d2f, (s.derivative(v + h) - s.derivative(v - h)) / (2 * h), 1e-7) << v;
  }
  // Interpolates the data; approximates the function.
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s.value(x[i]), y[i], 1e-15);
  EXPECT_NEAR(s.value(2.0), std::sin(2.0) * std::exp(-0.2), 2e-3);
}

TEST(CubicSpline, ExtrapolationPolicies) {
  const std::vector<double> x = {0, 1, 2, 3, 4};
  const std::vector<double> y = {1, 3, 2, 5, 4};
  gm::CubicSpline lin, clamp;
  ASSERT_TRUE(lin.fit(x, y, gm::Extrapolation::Linear));
  ASSERT_TRUE(clamp.fit(x, y, gm::Extrapolation::Clamp));
  const double d0 = lin.derivative(0.0), d4 = lin.derivative(4.0);
  EXPECT_NEAR(lin.value(-2.0), 1.0 - 2.0 * d0, 1e-12);
  EXPECT_NEAR(lin.value(6.0), 4.0 + 2.0 * d4, 1e-12);
  EXPECT_NEAR(lin.derivative(6.0), d4, 1e-12);
  EXPECT_EQ(lin.second_derivative(6.0), 0.0);
  EXPECT_NEAR(clamp.value(-2.0), 1.0, 1e-15);
  EXPECT_NEAR(clamp.value(9.0), 4.0, 1e-12);
  EXPECT_EQ(clamp.derivative(9.0), 0.0);
}

TEST(CubicSpline, RejectsBadInputNamingThePoint) {
  gm::CubicSpline s;
  std::string err;
  EXPECT_FALSE(s.fit({0, 1, 2}, {0, 1, 2}, gm::Extrapolation::Linear, &err));
  EXPECT_NE(err.find("at least 4"), std::string::npos) << err;
  EXPECT_FALSE(s.fit({0, 1, 1, 2}, {0, 1, 2, 3}, gm::Extrapolation::Linear, &err));
  EXPECT_NE(err.find("point 2"), std::string::npos) << err;
  EXPECT_FALSE(s.fit({0, 1, 2, 3}, {0, NAN, 2, 3}, gm::Extrapolation::Linear, &err));
  EXPECT_NE(err.find("point 1"), std::string::npos) << err;
  EXPECT_TRUE(s.empty());
}

TEST(CubicSpline, AutoDiffGivesTheSplineDerivative) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const std::vector<double> x = {0, 0.5, 1.5, 2, 3, 4.5};
  const std::vector<double> y = {0, 0.2, 1.1, 0.7, -0.3, 0.4};
  gm::CubicSpline s;
  ASSERT_TRUE(s.fit(x, y, gm::Extrapolation::Linear));
  for (double v : {-1.0, 0.3, 1.7, 2.9, 4.4, 6.0}) {
    const AD a(v, 1, 0);
    const gm::SplineValue<AD> e = s.eval(a);
    EXPECT_NEAR(e.f.value(), s.value(v), 1e-15);
    EXPECT_NEAR(e.f.derivatives()[0], s.derivative(v), 1e-14);
    EXPECT_NEAR(e.df.derivatives()[0], s.second_derivative(v), 1e-13);
  }
}
