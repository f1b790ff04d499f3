#include "gnc/guidance/lateral_logic.hpp"

#include <cmath>

namespace gnc::guidance {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double deadband_half_width(const DeadbandConfig& c, double v) {
  if (v >= c.velocity_high_mps) return c.width_high_rad;
  if (v <= c.velocity_low_mps) return c.width_low_rad;
  const double s = (v - c.velocity_low_mps) / (c.velocity_high_mps - c.velocity_low_mps);
  return c.width_low_rad + s * (c.width_high_rad - c.width_low_rad);
}

double bearing_to(double lon, double lat, double lon_t, double lat_t) {
  const double dlon = lon_t - lon;
  const double y = std::sin(dlon) * std::cos(lat_t);
  const double x = std::cos(lat) * std::sin(lat_t) - std::sin(lat) * std::cos(lat_t) * std::cos(dlon);
  return std::atan2(y, x);
}

double central_angle(double lon, double lat, double lon_t, double lat_t) {
  const double s_lat = std::sin(0.5 * (lat_t - lat));
  const double s_lon = std::sin(0.5 * (lon_t - lon));
  const double h = s_lat * s_lat + std::cos(lat) * std::cos(lat_t) * s_lon * s_lon;
  return 2.0 * std::asin(std::sqrt(h < 1.0 ? h : 1.0));
}

double wrap_angle(double a) {
  if (a > -kPi && a <= kPi) return a;  // exact inside the range (no a + pi - pi rounding)
  double w = std::fmod(a, 2.0 * kPi);  // exact, in (-2 pi, 2 pi)
  if (w > kPi) w -= 2.0 * kPi;
  else if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

int BankSignLogic::update(double e, double half_width) {
  if (sign_ == 0) {
    sign_ = e > 0.0 ? -1 : 1;
  } else if (sign_ > 0 && e > half_width) {  // turning right and too far right: reverse
    sign_ = -1;
    ++reversals_;
  } else if (sign_ < 0 && e < -half_width) {  // turning left and too far left: reverse
    sign_ = 1;
    ++reversals_;
  }
  return sign_;
}

}  // namespace gnc::guidance
