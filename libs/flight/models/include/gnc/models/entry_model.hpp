// The bundle a trajectory model needs: planet, vehicle, atmosphere and aerodynamics.
// Atmo must provide `template <class S> AtmosphereValue<S> eval(const S& h) const`
// (AtmosphereTable, PerturbedAtmosphere); Aero must provide
// `template <class S> AeroValue<S> eval(const S& mach) const` (AeroTable, PerturbedAero).
#pragma once

#include "gnc/models/constants.hpp"
#include "gnc/models/vehicle.hpp"

namespace gnc::models {

template <class Atmo, class Aero>
struct EntryModel {
  Planet planet;
  Vehicle vehicle;
  Atmo atmosphere;
  Aero aero;
};

template <class Atmo, class Aero>
EntryModel<Atmo, Aero> make_entry_model(const Planet& p, const Vehicle& v, const Atmo& atmo,
                                        const Aero& aero) {
  return EntryModel<Atmo, Aero>{p, v, atmo, aero};
}

}  // namespace gnc::models
