// Miss distance of a terminal point from the target on the sphere of radius r_M (Table 2.2):
// horizontal = great-circle distance; downrange and crossrange are its components along and
// across the approach direction, the initial great-circle bearing from the entry point to the
// target evaluated at the target (i.e. the final course of that great circle). Downrange > 0:
// beyond the target (overshoot); crossrange > 0: to the right of the approach direction.
// horizontal^2 = downrange^2 + crossrange^2 exactly. Altitude miss = h - h_target.
#pragma once

namespace gnc::guidance {

struct Miss {
  double horizontal_km = 0.0;
  double downrange_km = 0.0;
  double crossrange_km = 0.0;
  double altitude_km = 0.0;
};

struct GeoPoint {
  double longitude_rad;
  double latitude_rad;
};

// Great-circle distance (haversine) [m] on radius r.
double great_circle_distance(GeoPoint a, GeoPoint b, double r);

Miss miss_distance(GeoPoint entry, GeoPoint target, double target_altitude_m, GeoPoint terminal,
                   double terminal_altitude_m);

}  // namespace gnc::guidance
