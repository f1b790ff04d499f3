// Crossrange control by bank reversals (Section 3.1.4): the bank sign is held while the heading
// error to the target stays inside a deadband and reversed when the error leaves it on the side
// the current sign drives it to. The deadband narrows linearly with velocity.
//
// Heading chi is measured clockwise from north; a positive bank angle turns right (chi grows,
// (2.17c)). The heading error is e = wrap(chi - chi_target), chi_target the initial great-circle
// bearing from the vehicle to the target point.
#pragma once

#include <cstdint>

namespace gnc::guidance {

struct DeadbandConfig {
  double width_high_rad = 0.0;  // half-width at and above velocity_high
  double width_low_rad = 0.0;   // half-width at and below velocity_low
  double velocity_high_mps = 0.0;
  double velocity_low_mps = 0.0;  // < velocity_high_mps
};

// Half-width of the heading-error deadband at velocity v (linear between the two points).
double deadband_half_width(const DeadbandConfig& c, double v);

// Initial great-circle bearing from (lon, lat) to (lon_t, lat_t), clockwise from north, (-pi, pi].
double bearing_to(double lon, double lat, double lon_t, double lat_t);

// Central angle between (lon, lat) and (lon_t, lat_t) on the sphere (haversine form) [rad]; the
// great-circle distance is the radius times it.
double central_angle(double lon, double lat, double lon_t, double lat_t);

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

// Bank-sign state machine with hysteresis. sign() is 0 until the first update.
class BankSignLogic {
 public:
  // Returns the sign to command (+1 or -1). The first call picks the sign that turns towards
  // the target (e > 0: -1, else +1) without counting a reversal.
  int update(double heading_error_rad, double half_width_rad);
  int sign() const { return sign_; }
  int32_t reversals() const { return reversals_; }

 private:
  int sign_ = 0;
  int32_t reversals_ = 0;
};

}  // namespace gnc::guidance
