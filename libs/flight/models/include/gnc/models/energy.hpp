// Specific energy (2.20), normalised to zero potential at the surface, and its time rate
// (2.21) on a non-rotating planet.
#pragma once

#include "gnc/models/constants.hpp"

namespace gnc::models {

// E = v^2/2 - (mu/(r_M + h) - mu/r_M)  (2.20)
template <class S>
S specific_energy(const Planet& planet, const S& h, const S& v) {
  return 0.5 * v * v - (planet.mu / (planet.radius + h) - planet.mu / planet.radius);
}

// dE/dt = -v D  (2.21, non-rotating planet)
template <class S>
S energy_rate_nonrotating(const S& v, const S& drag) {
  return -v * drag;
}

}  // namespace gnc::models
