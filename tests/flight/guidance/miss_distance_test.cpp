#include "gnc/guidance/miss_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/constants.hpp"

using namespace gnc::guidance;
constexpr double d = gnc::models::kDegToRad;

// Along a meridian the great-circle distance is r * dlat exactly.
TEST(MissDistance, MeridianDistanceIsArcLength) {
  EXPECT_NEAR(great_circle_distance({0.3, 0.1}, {0.3, 0.25}, 1000.0), 150.0, 1e-9);
}

// Approach from the west along the equator: a point east of the target is pure overshoot, a
// point south of it is to the right of the approach direction.
TEST(MissDistance, DownrangeAndCrossrangeComponents) {
  const GeoPoint entry{-10 * d, 0}, target{0, 0};
  const double km_per_rad = gnc::models::kMarsRadius / 1000.0;
  Miss m = miss_distance(entry, target, 10000, {0.001, 0.0}, 11000);
  EXPECT_NEAR(m.downrange_km, 0.001 * km_per_rad, 1e-6);
  EXPECT_NEAR(m.crossrange_km, 0.0, 1e-6);
  EXPECT_NEAR(m.altitude_km, 1.0, 1e-12);
  m = miss_distance(entry, target, 10000, {0.0, -0.001}, 10000);
  EXPECT_NEAR(m.crossrange_km, 0.001 * km_per_rad, 1e-6);
  EXPECT_NEAR(m.downrange_km, 0.0, 1e-6);
  m = miss_distance(entry, target, 10000, {0.0007, 0.0003}, 10000);
  EXPECT_NEAR(std::hypot(m.downrange_km, m.crossrange_km), m.horizontal_km, 1e-9);
}
