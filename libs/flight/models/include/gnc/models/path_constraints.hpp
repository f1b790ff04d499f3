// Path-constraint quantities: heat flux (2.26), dynamic pressure (2.27), load factor (2.28).
#pragma once

#include <cmath>

#include "gnc/models/constants.hpp"

namespace gnc::models {

// Sutton-Graves stagnation heat flux q = k_p sqrt(rho / r_n) v^3 [W/m^2]  (2.26)
template <class S>
S heat_flux(const S& rho, const S& v, double nose_radius, double k_p = kSuttonGravesMars) {
  using std::sqrt;
  return k_p * sqrt(rho / nose_radius) * v * v * v;
}

// d = rho v^2 / 2 [Pa]  (2.27)
template <class S>
S dynamic_pressure(const S& rho, const S& v) {
  return 0.5 * rho * v * v;
}

// n = sqrt(D^2 + L^2) / g_E  (2.28)
template <class S>
S load_factor(const S& drag, const S& lift) {
  using std::sqrt;
  return sqrt(drag * drag + lift * lift) / kEarthGravity;
}

}  // namespace gnc::models
