// Time-domain equations of motion of the guidance model, no wind, written directly in the
// trajectory axes (the aerodynamic force is -D e_v + L (cos sigma e_n + sin sigma e_b): the air
// speed is v). Two planets:
// - Planet::guidance() (the thesis's guidance model, Problem 6.15): non-rotating spherical planet,
//   central gravity, i.e. (2.17) with Omega = 0 as the guidance problem uses them (6.16b).
//   Mathematically identical to time_rates(m, x, sigma), equal to it up to rounding
//   (tests/flight/models), at about half the cost: 4 sin/cos pairs (sin_cos.hpp) instead of 6, no
//   square roots, no NED vectors:
//     h'      = v sin g                                                 (2.15a)
//     lambda' = v cos g sin chi / (r cos phi)                           (2.15b)
//     phi'    = v cos g cos chi / r                                     (2.15c)
//     v'      = -D - g_r sin g                                          (2.17a)
//     gamma'  = (L cos sigma - g_r cos g + v^2/r cos g) / v             (2.17b)
//     chi'    = (L sin sigma + v^2/r cos^2 g sin chi tan phi) / (v cos g)  (2.17c)
//   with r = r_M + h (2.8), g_r = mu/r^2 (2.7), D and L from (2.2) at Mach v/c(h) (2.6).
// - a rotating planet and/or J2 (m.planet.rotation or j2_on; the catalog prepared on the rotating
//   planet, scenario key guidance.trajectory_update.catalog_planet): gravity (gravity.hpp: central
//   + J2) and the aerodynamic force projected on the trajectory axes, then the simulation's own
//   rotating equations (eom_time.hpp, rates_from_trajectory_force: Coriolis and centrifugal
//   terms of (2.17)); equal to time_rates(m, x, sigma) without wind up to rounding.
#pragma once

#include <cmath>

#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/entry_model.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/gravity.hpp"
#include "gnc/models/sin_cos.hpp"
#include "gnc/models/state.hpp"

namespace gnc::models {

// Aerodynamic quantities of the guidance model at altitude h and speed v (no wind).
template <class S>
struct GuidanceAero {
  S rho;         // density [kg/m^3]
  S drag, lift;  // D, L [m/s^2] (2.2)
};

template <class S, class Atmo, class Aero>
GuidanceAero<S> guidance_aero(const EntryModel<Atmo, Aero>& m, const S& h, const S& v) {
  const auto atm = m.atmosphere.density_sound(h);  // values only: no derivative is needed here
  const auto co = m.aero.coefficients(S(v / atm.c));  // (2.6)
  const AeroAccelerations<S> da = aero_accelerations(atm.rho, v, co.cd, co.cl, m.vehicle.mass, m.vehicle.area);
  return {atm.rho, da.drag, da.lift};
}

// The rates and, for path and Lagrange terms at the same point, the density, D and L.
template <class S>
struct GuidanceRates {
  StateVector<S> dx;
  S rho;
  S drag, lift;  // D, L [m/s^2] (2.2), as guidance_aero gives them
};

// With the bank angle given by its sine and cosine (a caller that needs them too computes them once).
template <class S, class Atmo, class Aero>
GuidanceRates<S> guidance_rates(const EntryModel<Atmo, Aero>& m, const StateVector<S>& x, const S& ss,
                                const S& cs) {
  const S v = x[kV];
  const GuidanceAero<S> a = guidance_aero(m, x[kH], v);
  const S r = m.planet.radius + x[kH];  // (2.8)
  StateTrig<S> t;
  sin_cos(x[kGamma], t.sg, t.cg);
  sin_cos(x[kChi], t.sc, t.cc);
  sin_cos(x[kLat], t.sp, t.cp);
  const S &sg = t.sg, &cg = t.cg, &sc = t.sc, &cc = t.cc, &sp = t.sp, &cp = t.cp;
  GuidanceRates<S> out;
  if (m.planet.rotation || m.planet.j2_on) {
    const Gravity<S> g = gravity(m.planet, r, sp, cp);  // central + J2 (gravity.hpp)
    const S a_v = -a.drag + g.north * cg * cc - g.down * sg;
    const S a_n = a.lift * cs - g.north * sg * cc - g.down * cg;
    const S a_b = a.lift * ss - g.north * sc;
    out.dx = rates_from_trajectory_force(m.planet, x, r, t, a_v, a_n, a_b);  // (2.15, 2.17)
  } else {
    const S gr = m.planet.mu / (r * r);  // (2.7)
    const S v2r = v * v / r;
    out.dx[kH] = v * sg;                                          // (2.15a)
    out.dx[kLon] = v * cg * sc / (r * cp);                        // (2.15b)
    out.dx[kLat] = v * cg * cc / r;                               // (2.15c)
    out.dx[kV] = -a.drag - gr * sg;                               // (2.17a)
    out.dx[kGamma] = (a.lift * cs - gr * cg + v2r * cg) / v;      // (2.17b)
    out.dx[kChi] = (a.lift * ss + v2r * cg * cg * sc * sp / cp) / (v * cg);  // (2.17c)
  }
  out.rho = a.rho;
  out.drag = a.drag;
  out.lift = a.lift;
  return out;
}

template <class S, class Atmo, class Aero>
GuidanceRates<S> guidance_rates(const EntryModel<Atmo, Aero>& m, const StateVector<S>& x, const S& sigma) {
  S ss, cs;
  sin_cos(sigma, ss, cs);
  return guidance_rates(m, x, ss, cs);
}

}  // namespace gnc::models
