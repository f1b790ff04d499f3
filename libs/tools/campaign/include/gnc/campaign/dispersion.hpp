// The dispersions of one Monte Carlo case (thesis Section 6.5.1, Table 6.4), drawn uniformly
// from a per-case seed, and their application to the campaign's base scenario.
// Ranges (docs/montecarlo.md): entry altitude +-3000 m, longitude +-0.3265 deg, latitude
// +-0.1632 deg, velocity +-200 m/s, flight-path and heading angles +-1 deg, mass +-20 kg;
// atmosphere blend [-1, 1] (cold-clear .. warm-dusty), density sine amplitude [0, 0.5] at entry
// and [0, 0.1] at parachute altitude, wavelength [10, 40] km, phase [0, 360) deg; CD and CL
// sines amplitude [0, 0.1], wavelength [2, 20] Mach, phase [0, 360) deg; a sinusoidal wind in
// altitude (Figure 6.15) of amplitude [0, 200] m/s at entry and [0, 40] m/s at parachute altitude
// (the density's 5:1 taper), wavelength [10, 40] km, phase and direction [0, 360) deg.
#pragma once

#include <cstdint>

#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

struct DispersionBounds {
  double altitude_m = 3000.0;
  double longitude_deg = 0.3265;
  double latitude_deg = 0.1632;
  double velocity_mps = 200.0;
  double flight_path_deg = 1.0;
  double heading_deg = 1.0;
  double mass_kg = 20.0;
  double density_amplitude_entry = 0.5;
  double density_amplitude_chute = 0.1;
  double density_wavelength_min_m = 10000.0;
  double density_wavelength_max_m = 40000.0;
  double aero_amplitude = 0.1;
  double aero_wavelength_min_mach = 2.0;
  double aero_wavelength_max_mach = 20.0;
  double wind_amplitude_entry_mps = 200.0;
  double wind_amplitude_chute_mps = 40.0;
  double wind_wavelength_min_m = 10000.0;
  double wind_wavelength_max_m = 40000.0;
};

struct Dispersion {
  scenario::Perturbations perturbations;  // entry-state offsets and mass offset
  double atmosphere_blend = 0.0;
  scenario::DensitySine density_sine;
  scenario::MachSine cd_sine;
  scenario::MachSine cl_sine;
  scenario::WindSine wind_sine;
};

// Draws every dispersion from gnc::random::RandomSource(derive_seed(case_seed, kDispersionStream))
// in a fixed order; the case seed itself seeds the run's noise streams.
inline constexpr uint64_t kDispersionStream = 100;
Dispersion draw_dispersion(uint64_t case_seed, const DispersionBounds& b = {});

// The base scenario with the dispersion applied (replacing its perturbations, atmosphere blend
// and sine, aerodynamic sines and wind) and seed = case_seed.
scenario::Scenario apply_dispersion(const scenario::Scenario& base, const Dispersion& d, uint64_t case_seed);

}  // namespace gnc::campaign
