// Sigma ellipses against analytic cases: a symmetric point set of known covariance, rotated;
// outline points at Mahalanobis distance k (checked with the explicit inverse covariance); the
// fractions of a large seeded normal sample inside the k-sigma contours, 1 - exp(-k^2 / 2).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gnc/campaign/campaign_summary.hpp"
#include "gnc/campaign/ellipse.hpp"
#include "gnc/random/random_source.hpp"

namespace gc = gnc::campaign;

namespace {
constexpr double kPi = 3.14159265358979323846;

// (+-a, 0), (0, +-b) rotated by theta and shifted by (cx, cy): mean (cx, cy), covariance
// R diag(2a^2/3, 2b^2/3) R^T (sum of squares 2a^2 over n - 1 = 3).
void cross_points(double a, double b, double theta, double cx, double cy, std::vector<double>& x, std::vector<double>& y) {
  const double u[] = {a, -a, 0, 0}, v[] = {0, 0, b, -b};
  x.clear();
  y.clear();
  for (int i = 0; i < 4; ++i) {
    x.push_back(cx + std::cos(theta) * u[i] - std::sin(theta) * v[i]);
    y.push_back(cy + std::sin(theta) * u[i] + std::cos(theta) * v[i]);
  }
}
}  // namespace

TEST(Ellipse, RotatedCrossHasAnalyticAxesAndAngle) {
  for (double theta : {0.0, 0.3, -1.1, 1.4}) {
    std::vector<double> x, y;
    cross_points(3.0, 1.0, theta, 5.0, -2.0, x, y);
    const gc::Ellipse e = gc::sigma_ellipse(x, y);
    EXPECT_NEAR(e.cx, 5.0, 1e-12);
    EXPECT_NEAR(e.cy, -2.0, 1e-12);
    EXPECT_NEAR(e.major, 3.0 * std::sqrt(2.0 / 3.0), 1e-12);
    EXPECT_NEAR(e.minor, 1.0 * std::sqrt(2.0 / 3.0), 1e-12);
    EXPECT_NEAR(e.angle_rad, theta, 1e-12) << theta;
    const double l1 = 2.0 * 9.0 / 3.0, l2 = 2.0 / 3.0, c = std::cos(theta), s = std::sin(theta);
    EXPECT_NEAR(e.sxx, l1 * c * c + l2 * s * s, 1e-12);
    EXPECT_NEAR(e.syy, l1 * s * s + l2 * c * c, 1e-12);
    EXPECT_NEAR(e.sxy, (l1 - l2) * s * c, 1e-12);
  }
}

TEST(Ellipse, OutlineLiesAtMahalanobisDistanceK) {
  const std::vector<double> x = {1.0, 2.5, -0.5, 4.0, 0.2, 3.3}, y = {0.3, 1.9, -1.2, 2.2, 0.9, 0.1};
  const gc::Ellipse e = gc::sigma_ellipse(x, y);
  const double det = e.sxx * e.syy - e.sxy * e.sxy;
  const double i11 = e.syy / det, i22 = e.sxx / det, i12 = -e.sxy / det;  // inverse covariance
  for (double k : {1.0, 2.0, 3.0}) {
    std::vector<double> ox, oy;
    gc::ellipse_outline(e, k, 37, ox, oy);
    ASSERT_EQ(ox.size(), 37u);
    EXPECT_EQ(ox.front(), ox.back());
    EXPECT_EQ(oy.front(), oy.back());
    for (size_t i = 0; i < ox.size(); ++i) {
      const double dx = ox[i] - e.cx, dy = oy[i] - e.cy;
      EXPECT_NEAR(std::sqrt(i11 * dx * dx + 2 * i12 * dx * dy + i22 * dy * dy), k, 1e-12);
      EXPECT_NEAR(gc::mahalanobis(e, ox[i], oy[i]), k, 1e-12);
    }
  }
}

TEST(Ellipse, NormalSampleFractionsInsideSigmaContours) {
  gnc::random::RandomSource rng(42);
  std::vector<double> x, y;
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.normal(4.0), v = rng.normal(1.0);
    x.push_back(1.0 + 0.8 * u - 0.6 * v);  // rotated, correlated
    y.push_back(-3.0 + 0.6 * u + 0.8 * v);
  }
  const gc::Ellipse e = gc::sigma_ellipse(x, y);
  EXPECT_NEAR(e.major, 4.0, 0.08);
  EXPECT_NEAR(e.minor, 1.0, 0.02);
  EXPECT_NEAR(e.angle_rad, std::atan2(0.6, 0.8), 0.01);
  for (int k = 1; k <= 3; ++k) {
    int inside = 0;
    for (size_t i = 0; i < x.size(); ++i) inside += gc::mahalanobis(e, x[i], y[i]) <= k;
    EXPECT_NEAR(inside / 20000.0, 1.0 - std::exp(-0.5 * k * k), 0.01) << k;
  }
}

TEST(Ellipse, BadInput) {
  EXPECT_THROW(gc::sigma_ellipse({1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(gc::sigma_ellipse({1.0, 2.0}, {1.0}), std::invalid_argument);
  const gc::Ellipse line = gc::sigma_ellipse({0.0, 1.0, 2.0}, {0.0, 2.0, 4.0});  // degenerate: on a line
  EXPECT_NEAR(line.minor, 0.0, 1e-7);
  EXPECT_NEAR(line.angle_rad, std::atan2(2.0, 1.0), 1e-12);
  EXPECT_THROW(gc::mahalanobis(line, 0.0, 0.0), std::invalid_argument);
}

TEST(Ellipse, SummaryJsonHoldsTheDownCrossEllipse) {
  std::vector<double> down, cross;
  cross_points(3.0, 1.0, 0.3, -2.0, 0.5, down, cross);
  std::vector<gc::CaseRow> rows;
  for (size_t i = 0; i < down.size(); ++i) {
    gc::CaseRow r;
    r.index = i;
    r.mode = "m";
    r.completed = true;
    r.miss.downrange_km = down[i];
    r.miss.crossrange_km = cross[i];
    r.miss.horizontal_km = std::hypot(down[i], cross[i]);
    rows.push_back(r);
  }
  const nlohmann::json j = nlohmann::json::parse(gc::campaign_summary_json(rows, {"m"}, 1.0));
  const auto& e = j.at("modes").at("m").at("ellipse_km");
  EXPECT_NEAR(e.at("downrange_mean").get<double>(), -2.0, 1e-12);
  EXPECT_NEAR(e.at("crossrange_mean").get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(e.at("major_1s").get<double>(), 3.0 * std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.at("minor_1s").get<double>(), std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.at("major_angle_deg").get<double>(), 0.3 * 180.0 / kPi, 1e-10);
  // The four points lie at Mahalanobis distance sqrt(3/2) = 1.22: outside 1 sigma, inside 2.
  EXPECT_EQ(e.at("inside_1s").get<double>(), 0.0);
  EXPECT_EQ(e.at("inside_2s").get<double>(), 1.0);
  EXPECT_EQ(e.at("inside_3s").get<double>(), 1.0);
  rows.resize(2);
  const nlohmann::json two = nlohmann::json::parse(gc::campaign_summary_json(rows, {"m"}, 1.0));
  EXPECT_TRUE(two.at("modes").at("m").at("ellipse_km").is_null());
}
