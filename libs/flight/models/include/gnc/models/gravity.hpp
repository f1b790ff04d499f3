// Gravity: central field (2.7) plus the J2 zonal term, as radial and north components of the
// gravitational acceleration at radius r and geocentric latitude phi.
//
// Potential U = mu/r * (1 - J2 (R/r)^2 P2(sin phi)),  P2(x) = (3x^2 - 1)/2; g = grad U:
//   g_r (pointing down, towards the centre, positive) = mu/r^2 * (1 - 1.5 J2 (R/r)^2 (3 sin^2 phi - 1))
//   g_n (pointing north, positive)                   = -3 mu/r^2 * J2 (R/r)^2 sin phi cos phi
// With J2 = 0: g_r = mu/r^2 (2.7), g_n = 0.
#pragma once

#include <cmath>

#include "gnc/models/constants.hpp"

namespace gnc::models {

template <class S>
struct Gravity {
  S down;   // radial component towards the planet centre [m/s^2]
  S north;  // local-north component [m/s^2]
};

// With the latitude given by its sine and cosine (a caller that needs them too computes them once).
template <class S>
Gravity<S> gravity(const Planet& planet, const S& r, const S& sin_phi, const S& cos_phi) {
  const S g0 = planet.mu / (r * r);  // (2.7)
  const double j2 = planet.j2_coefficient();
  if (j2 == 0.0) return {g0, S(g0 * 0.0)};
  const S k = (planet.radius / r) * (planet.radius / r) * j2;
  return {g0 * (1.0 - 1.5 * k * (3.0 * sin_phi * sin_phi - 1.0)), -3.0 * g0 * k * sin_phi * cos_phi};
}

template <class S>
Gravity<S> gravity(const Planet& planet, const S& r, const S& phi) {
  using std::cos;
  using std::sin;
  return gravity(planet, r, S(sin(phi)), S(cos(phi)));
}

// Central gravity magnitude mu/r^2 at altitude h (2.7, 2.8).
template <class S>
S central_gravity(const Planet& planet, const S& h) {
  const S r = planet.radius + h;  // (2.8)
  return planet.mu / (r * r);     // (2.7)
}

}  // namespace gnc::models
