#include "gnc/scenario/derived.hpp"

#include <cmath>

#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/csv_loaders.hpp"
#include "gnc/models/energy.hpp"

namespace gnc::scenario {
namespace {

uint32_t round_ticks(double x) { return static_cast<uint32_t>(std::llround(x)); }
}  // namespace

double specific_energy_jkg(double altitude_m, double velocity_mps) {
  return models::specific_energy(models::Planet{}, altitude_m, velocity_mps);  // (2.20), Table 2.2
}

double stop_energy_jkg(const Scenario& s) {
  return s.stop.energy_jkg ? *s.stop.energy_jkg : specific_energy_jkg(s.target.altitude_m, s.target.velocity_mps);
}

double nominal_density_at_target_kgm3(const Scenario& s) {
  const models::AtmosphereTable t = s.atmosphere.table == "builtin"
                                        ? models::make_atmosphere(models::AtmosphereVariant::Nominal)
                                        : models::load_atmosphere_csv(s.atmosphere.table);
  return t.density(s.target.altitude_m);
}

double max_dynamic_pressure_pa(const Scenario& s) {
  if (s.target.max_dynamic_pressure_pa) return *s.target.max_dynamic_pressure_pa;
  const double v = kParachuteCriticalVelocityMps;
  return 0.5 * nominal_density_at_target_kgm3(s) * v * v;  // (6.1) with v_max_f of (6.2)
}

double step_s(const Scenario& s) { return 1.0 / s.simulation.rate_hz; }

uint32_t update_period_ticks(const Scenario& s) {
  return round_ticks(s.guidance.trajectory_update.period_s * s.simulation.rate_hz);
}

uint32_t update_latency_ticks(const Scenario& s) {
  return round_ticks(s.guidance.trajectory_update.latency_s * s.simulation.rate_hz);
}

uint32_t tracking_every_ticks(const Scenario& s) {
  return round_ticks(s.simulation.rate_hz / s.guidance.tracking.rate_hz);
}

Entry perturbed_entry(const Scenario& s) {
  const Perturbations& p = s.perturbations;
  Entry e = s.entry;
  e.altitude_m += p.altitude_m;
  e.longitude_deg += p.longitude_deg;
  e.latitude_deg += p.latitude_deg;
  e.velocity_mps += p.velocity_mps;
  e.flight_path_deg += p.flight_path_deg;
  e.heading_deg += p.heading_deg;
  return e;
}

double perturbed_mass_kg(const Scenario& s) { return s.vehicle.mass_kg + s.perturbations.mass_kg; }

bool uses_catalog(const TrajectoryUpdate& u) {
  return u.mode == UpdateMode::Sensitivity ||
         (u.mode == UpdateMode::Fixed && u.fixed_reference == FixedReference::Catalog);
}

double open_loop_bank_deg(const OpenLoop& o, double time_s) {
  const std::vector<BankPoint>& p = o.schedule;
  if (p.empty()) return o.constant_bank_deg;
  if (time_s <= p.front().time_s) return p.front().bank_deg;
  if (time_s >= p.back().time_s) return p.back().bank_deg;
  size_t i = 1;
  while (p[i].time_s < time_s) ++i;
  const double w = (time_s - p[i - 1].time_s) / (p[i].time_s - p[i - 1].time_s);
  return p[i - 1].bank_deg + w * (p[i].bank_deg - p[i - 1].bank_deg);
}

}  // namespace gnc::scenario
