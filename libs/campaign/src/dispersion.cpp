#include "gnc/campaign/dispersion.hpp"

#include <cmath>

#include "gnc/random/random_source.hpp"

namespace gnc::campaign {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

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
  const double speed = r.uniform(0.0, b.wind_speed_mps);
  const double direction = r.uniform(0.0, 2.0 * kPi);  // towards which the air moves, from north
  d.wind_north_mps = speed * std::cos(direction);
  d.wind_east_mps = speed * std::sin(direction);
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
  s.wind.model = scenario::WindModel::Constant;
  s.wind.table.clear();
  s.wind.north_mps = d.wind_north_mps;
  s.wind.east_mps = d.wind_east_mps;
  return s;
}

}  // namespace gnc::campaign
