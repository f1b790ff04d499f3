#include "gnc/models/atmosphere.hpp"

#include <cmath>

namespace gnc::models {

bool AtmosphereTable::fit(const std::vector<double>& altitude_m,
                          const std::vector<double>& density_kgm3,
                          const std::vector<double>& sound_speed_mps, std::string* error) {
  const std::size_t n = altitude_m.size();
  if (density_kgm3.size() != n || sound_speed_mps.size() != n) {
    if (error) *error = "atmosphere: columns differ in length";
    return false;
  }
  std::vector<double> ln_rho(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(density_kgm3[i] > 0.0) || !(sound_speed_mps[i] > 0.0)) {
      if (error) *error = "atmosphere: density and speed of sound must be > 0 at row " + std::to_string(i);
      return false;
    }
    ln_rho[i] = std::log(density_kgm3[i]);
  }
  std::string e;
  if (!ln_rho_.fit(altitude_m, ln_rho, Extrapolation::Linear, &e) ||
      !sound_.fit(altitude_m, sound_speed_mps, Extrapolation::Clamp, &e)) {
    if (error) *error = "atmosphere: " + e;
    ln_rho_ = CubicSpline();
    sound_ = CubicSpline();
    return false;
  }
  rho_ = density_kgm3;
  c_ = sound_speed_mps;
  return true;
}

}  // namespace gnc::models
