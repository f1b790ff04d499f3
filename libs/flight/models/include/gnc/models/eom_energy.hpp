// Energy-domain equations of motion (2.23-2.25) for the guidance model: non-rotating planet,
// central gravity g = mu/r^2 (2.7), no wind. Derivatives with respect to the specific energy E
// (2.20), dE/dt = -v D (2.21). The Planet's rotation and J2 flags are ignored here.
#pragma once

#include <cmath>

#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/entry_model.hpp"
#include "gnc/models/gravity.hpp"
#include "gnc/models/state.hpp"

namespace gnc::models {

// d x / dE given drag D and lift L accelerations and bank angle sigma.
template <class S>
StateVector<S> energy_rates_from_aero(const Planet& planet, const StateVector<S>& x,
                                      const S& drag, const S& lift, const S& sigma) {
  using std::cos;
  using std::sin;
  const S r = planet.radius + x[kH];  // (2.8)
  const S g = planet.mu / (r * r);    // (2.7)
  const S v = x[kV], gam = x[kGamma], chi = x[kChi], phi = x[kLat];
  // Named S values (not expressions) keep AD derivative vectors coherent when an input, e.g.
  // sigma, is an AD constant with an empty derivative vector.
  const S sg = sin(gam), cg = cos(gam), sc = sin(chi), cc = cos(chi), sp = sin(phi), cp = cos(phi);
  const S cs = cos(sigma), ss = sin(sigma);
  const S lod = lift / drag;
  StateVector<S> d;
  d[kH] = -sg / drag;                                                  // (2.23a)
  d[kLon] = -cg * sc / (drag * r * cp);                                // (2.24a)
  d[kLat] = -cg * cc / (drag * r);                                     // (2.25a)
  d[kV] = (drag + g * sg) / (drag * v);                                // (2.25b)
  d[kGamma] = -lod * cs / (v * v) - (v / r - g / v) * cg / (drag * v); // (2.25c)
  d[kChi] = -lod * ss / (v * v * cg) - cg * sc * sp / cp / (drag * r); // (2.25d)
  return d;
}

template <class S, class Atmo, class Aero>
StateVector<S> energy_rates(const EntryModel<Atmo, Aero>& m, const StateVector<S>& x,
                            const S& sigma) {
  const auto atm = m.atmosphere.eval(x[kH]);
  const S mach = x[kV] / atm.c;  // (2.6)
  const auto co = m.aero.eval(mach);
  const AeroAccelerations<S> da =
      aero_accelerations(atm.rho, x[kV], co.cd, co.cl, m.vehicle.mass, m.vehicle.area);  // (2.2)
  return energy_rates_from_aero(m.planet, x, da.drag, da.lift, sigma);
}

}  // namespace gnc::models
