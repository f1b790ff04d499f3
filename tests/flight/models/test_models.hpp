// Shared fixtures for the models tests: the nominal entry model and random states.
#pragma once

#include <random>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/atmosphere_perturbation.hpp"
#include "gnc/models/entry_model.hpp"
#include "gnc/models/state.hpp"

namespace gnc::models::test {

using NominalModel = EntryModel<AtmosphereTable, AeroTable>;
using PerturbedModel = EntryModel<PerturbedAtmosphere, PerturbedAero>;

inline NominalModel nominal_model(const Planet& p) {
  static const AtmosphereTable atm = make_atmosphere(AtmosphereVariant::Nominal);
  static const AeroTable aero = AeroTable::representative();
  return make_entry_model(p, Vehicle{}, atm, aero);
}

inline PerturbedModel perturbed_model(const Planet& p) {
  static const AtmosphereTable c = make_atmosphere(AtmosphereVariant::ColdClear);
  static const AtmosphereTable n = make_atmosphere(AtmosphereVariant::Nominal);
  static const AtmosphereTable w = make_atmosphere(AtmosphereVariant::WarmDusty);
  AtmospherePerturbation ap;
  ap.blend = 0.4;
  ap.amplitude_entry = 0.1;
  ap.amplitude_chute = 0.02;
  ap.wavelength = 8e3;
  ap.phase = 0.7;
  AeroPerturbation cp;
  cp.cd_scale = 1.05;
  cp.cd_amplitude = 0.03;
  cp.cl_scale = 0.9;
  cp.cl_amplitude = 0.04;
  cp.cl_phase = 0.5;
  return make_entry_model(p, Vehicle{}, PerturbedAtmosphere(c, n, w, ap),
                          PerturbedAero(AeroTable::representative(), cp));
}

// Uniform in [a, b) from a seeded mt19937_64 (own transform: identical on every platform).
inline double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * (static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0));
}

// A random entry-like state: h 15-125 km, |lat| < 70 deg, v 600-5500 m/s, gamma -25..+5 deg.
inline StateVector<double> random_state(std::mt19937_64& g) {
  StateVector<double> x;
  x << uniform(g, 15e3, 125e3), uniform(g, -3.0, 3.0), uniform(g, -1.2, 1.2),
      uniform(g, 600.0, 5500.0), uniform(g, -0.44, 0.09), uniform(g, -3.1, 3.1);
  return x;
}

}  // namespace gnc::models::test
