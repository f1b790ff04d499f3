#include "gnc/guidance/miss_distance.hpp"

#include <cmath>

#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/constants.hpp"

namespace gnc::guidance {

double great_circle_distance(GeoPoint a, GeoPoint b, double r) {
  return r * central_angle(a.longitude_rad, a.latitude_rad, b.longitude_rad, b.latitude_rad);
}

Miss miss_distance(GeoPoint entry, GeoPoint target, double target_altitude_m, GeoPoint terminal,
                   double terminal_altitude_m) {
  const double r = models::kMarsRadius;
  Miss m;
  const double d = great_circle_distance(target, terminal, r);
  m.horizontal_km = d / 1000.0;
  m.altitude_km = (terminal_altitude_m - target_altitude_m) / 1000.0;
  if (d == 0.0) return m;
  // Final course of the entry->target great circle = reverse of the bearing target->entry.
  const double course =
      bearing_to(target.longitude_rad, target.latitude_rad, entry.longitude_rad, entry.latitude_rad) + models::kPi;
  const double to_terminal =
      bearing_to(target.longitude_rad, target.latitude_rad, terminal.longitude_rad, terminal.latitude_rad);
  m.downrange_km = m.horizontal_km * std::cos(to_terminal - course);
  m.crossrange_km = m.horizontal_km * std::sin(to_terminal - course);
  return m;
}

}  // namespace gnc::guidance
