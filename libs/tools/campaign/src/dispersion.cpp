#include "gnc/campaign/dispersion.hpp"

#include "gnc/random/random_source.hpp"

namespace gnc::campaign {

Dispersion draw_dispersion(uint64_t case_seed, const DispersionBounds& b) {
  random::RandomSource r(random::derive_seed(case_seed, kDispersionStream));
  auto sym = [&r](double a) { return r.uniform(-a, a); };
  Dispersion d;
  scenario::Perturbations& p = d.perturbations;  // Table 6.4, uniform
  p.altitude_m = sym(b.altitude_m);
  p.longitude_deg = sym(b.longitude_deg);
  p.latitude_deg = sym(b.latitude_deg);
  p.velocity_mps = sym(b.velocity_mps);
  p.flight_path_deg = sym(b.flight_path_deg);
  p.heading_deg = sym(b.heading_deg);
  p.mass_kg = sym(b.mass_kg);
  d.atmosphere_blend = r.uniform(-1.0, 1.0);
  d.density_sine.amplitude_entry = r.uniform(0.0, b.density_amplitude_entry);
  d.density_sine.amplitude_chute = r.uniform(0.0, b.density_amplitude_chute);
  d.density_sine.wavelength_m = r.uniform(b.density_wavelength_min_m, b.density_wavelength_max_m);
  d.density_sine.phase_deg = r.uniform(0.0, 360.0);
  for (scenario::MachSine* m : {&d.cd_sine, &d.cl_sine}) {
    m->amplitude = r.uniform(0.0, b.aero_amplitude);
    m->wavelength_mach = r.uniform(b.aero_wavelength_min_mach, b.aero_wavelength_max_mach);
    m->phase_deg = r.uniform(0.0, 360.0);
  }
  scenario::WindSine& w = d.wind_sine;
  w.amplitude_entry_mps = r.uniform(0.0, b.wind_amplitude_entry_mps);
  w.amplitude_chute_mps = r.uniform(0.0, b.wind_amplitude_chute_mps);
  w.wavelength_m = r.uniform(b.wind_wavelength_min_m, b.wind_wavelength_max_m);
  w.phase_deg = r.uniform(0.0, 360.0);
  w.direction_deg = r.uniform(0.0, 360.0);  // towards which the air moves, from north
  return d;
}

scenario::Scenario apply_dispersion(const scenario::Scenario& base, const Dispersion& d, uint64_t case_seed) {
  scenario::Scenario s = base;
  s.seed = case_seed;
  s.perturbations = d.perturbations;
  s.atmosphere.variant = scenario::AtmosphereVariant::Nominal;
  s.atmosphere.blend = d.atmosphere_blend;
  s.atmosphere.density_sine = d.density_sine;
  s.aerodynamics.cd_sine = d.cd_sine;
  s.aerodynamics.cl_sine = d.cl_sine;
  s.wind = scenario::Wind{};
  s.wind.model = scenario::WindModel::Sine;
  s.wind.sine = d.wind_sine;
  return s;
}

}  // namespace gnc::campaign
