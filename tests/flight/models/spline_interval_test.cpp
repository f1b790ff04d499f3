// The spline interval search: on uniform knots the direct index must give exactly the interval of
// the binary search (std::upper_bound, clamped), including at and next to every knot, outside the
// table, and on knots that are uniform only up to rounding; uneven knots keep the search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/cubic_spline.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;

namespace {

std::size_t searched(const std::vector<double>& x, double v) {  // the reference: binary search
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const std::size_t i = it == x.begin() ? 0 : static_cast<std::size_t>(it - x.begin()) - 1;
  return std::min(i, x.size() - 2);
}

gm::CubicSpline fitted(const std::vector<double>& x) {
  std::vector<double> y;
  for (double v : x) y.push_back(std::sin(1e-3 * v) + 0.1 * v * 1e-3);
  gm::CubicSpline s;
  EXPECT_TRUE(s.fit(x, y, gm::Extrapolation::Linear));
  return s;
}

// Every knot, its neighbours one and a few ulps away, the midpoints, outside, and random points.
void expect_same_intervals(const gm::CubicSpline& s) {
  const std::vector<double>& x = s.knots();
  std::vector<double> probes;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double lo = x[i], hi = x[i];
    for (int k = 0; k < 4; ++k) {
      lo = std::nextafter(lo, -INFINITY);
      hi = std::nextafter(hi, INFINITY);
      probes.insert(probes.end(), {lo, hi});
    }
    probes.push_back(x[i]);
    if (i + 1 < x.size()) probes.push_back(0.5 * (x[i] + x[i + 1]));
  }
  const double span = x.back() - x.front();
  probes.insert(probes.end(), {x.front() - span, x.back() + span, x.front() - 1e300, 1e300});
  std::mt19937_64 g(3);
  for (int k = 0; k < 2000; ++k) probes.push_back(gm::test::uniform(g, x.front() - 0.1 * span, x.back() + 0.1 * span));
  for (double v : probes) ASSERT_EQ(s.interval(v), searched(x, v)) << "x = " << v;
}

}  // namespace

TEST(SplineInterval, UniformTableIndexesDirectlyAndMatchesTheSearch) {
  std::vector<double> x;
  for (int i = 0; i <= 130; ++i) x.push_back(1000.0 * i);
  const gm::CubicSpline s = fitted(x);
  EXPECT_TRUE(s.uniform_knots());
  expect_same_intervals(s);
}

TEST(SplineInterval, KnotsUniformUpToRoundingMatchTheSearch) {
  std::vector<double> x;
  for (int i = 0; i <= 57; ++i) x.push_back(-3.7 + 0.1 * i);  // 0.1 is not exact: rounded knots
  const gm::CubicSpline s = fitted(x);
  EXPECT_TRUE(s.uniform_knots());
  expect_same_intervals(s);
}

TEST(SplineInterval, UnevenKnotsKeepTheSearch) {
  const gm::CubicSpline s = fitted({0.5, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0});
  EXPECT_FALSE(s.uniform_knots());
  expect_same_intervals(s);
}

TEST(SplineInterval, TheProjectAtmosphereTableIsUniform) {
  const gm::AtmosphereTable t = gm::make_atmosphere(gm::AtmosphereVariant::Nominal);
  const gm::CubicSpline s = fitted(t.altitudes());
  EXPECT_TRUE(s.uniform_knots());
  expect_same_intervals(s);
}
