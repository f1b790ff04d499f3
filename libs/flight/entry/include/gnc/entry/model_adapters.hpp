// Thin adapters that let the libs/flight/models EOM templates run on the entry problem's perturbation
// model without copying the tables: the atmosphere by reference, and the aerodynamic table by
// reference with the coefficients scaled by the AD-typed factors of (6.16f, 6.16g),
//   C_D -> C_D (1 + dD) m0/(m0 + dm),   C_L -> C_L (1 + dL) m0/(m0 + dm),
// which scales D and L exactly as (6.16f, 6.16g) do (D and L are linear in the coefficients).
#pragma once

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere.hpp"
#include "gnc/models/entry_model.hpp"

namespace gnc::entry {

using Model = models::EntryModel<models::AtmosphereTable, models::AeroTable>;

struct AtmosphereRef {
  const models::AtmosphereTable* table;
  template <class S>
  models::AtmosphereValue<S> eval(const S& h) const { return table->eval(h); }
  template <class S>
  models::DensitySound<S> density_sound(const S& h) const { return table->density_sound(h); }
};

template <class T>
struct ScaledAeroRef {
  const models::AeroTable* table;
  T drag_factor, lift_factor;
  template <class S>
  models::AeroValue<S> eval(const S& mach) const {
    const models::AeroValue<S> a = table->eval(mach);
    return {a.cd * drag_factor, a.cl * lift_factor, a.dcd_dm * drag_factor, a.dcl_dm * lift_factor};
  }
  template <class S>
  models::AeroCoefficients<S> coefficients(const S& mach) const {
    const models::AeroCoefficients<S> a = table->coefficients(mach);
    return {a.cd * drag_factor, a.cl * lift_factor};
  }
};

template <class T>
using PerturbedModel = models::EntryModel<AtmosphereRef, ScaledAeroRef<T>>;

// The model at parameter p (indices of gnc/entry/parameters.hpp), planet as in `m`.
template <class T>
PerturbedModel<T> perturbed_model(const Model& m, const T& dL, const T& dD, const T& dm) {
  const double m0 = m.vehicle.mass;
  const T mass_ratio = m0 / (dm + m0);
  return PerturbedModel<T>{m.planet, m.vehicle, AtmosphereRef{&m.atmosphere},
                           ScaledAeroRef<T>{&m.aero, (dD + 1.0) * mass_ratio, (dL + 1.0) * mass_ratio}};
}

}  // namespace gnc::entry
