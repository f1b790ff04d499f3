// Quantities derived from a validated scenario, so that every node computes them alike.
#pragma once

#include <cstdint>

#include "gnc/scenario/scenario.hpp"

namespace gnc::scenario {

// Specific energy (2.20) with the Table 2.2 constants (gnc_models), J/kg, zero potential at the
// surface.
double specific_energy_jkg(double altitude_m, double velocity_mps);

// stop.energy_jkg if given, else E(target.altitude_m, target.velocity_mps).
double stop_energy_jkg(const Scenario& s);

// The thesis's critical parachute velocity at the opening altitude, (6.2): 0.55 kPa on its MCD
// atmosphere at 10 km (docs/models.md, "Parachute limit").
inline constexpr double kParachuteCriticalVelocityMps = 500.0;

// The nominal atmosphere's density at target.altitude_m [kg/m^3]: the builtin nominal table, or
// the scenario's atmosphere table (which has no variants). Throws for an unreadable table.
double nominal_density_at_target_kgm3(const Scenario& s);

// The parachute dynamic-pressure limit [Pa]: target.max_dynamic_pressure_pa if given, else
// 0.5 rho_nominal(h_f) v_crit^2 with v_crit = kParachuteCriticalVelocityMps (6.2) (about 722 Pa
// on the builtin table at 10 km).
double max_dynamic_pressure_pa(const Scenario& s);

// Lockstep step 1 / simulation.rate_hz, s.
double step_s(const Scenario& s);

// Ticks per trajectory update (period_s / step), latency in ticks (>= 1) and ticks per
// tracking cycle (simulation.rate_hz / tracking.rate_hz); validation makes them whole.
uint32_t update_period_ticks(const Scenario& s);
uint32_t update_latency_ticks(const Scenario& s);
uint32_t tracking_every_ticks(const Scenario& s);

// Entry state and mass with the perturbation offsets added.
Entry perturbed_entry(const Scenario& s);
double perturbed_mass_kg(const Scenario& s);

// The open-loop bank command at time t, deg.
double open_loop_bank_deg(const OpenLoop& o, double time_s);

// True if the trajectory-update mode reads guidance.trajectory_update.catalog: mode
// sensitivity, or mode fixed with fixed_reference catalog.
bool uses_catalog(const TrajectoryUpdate& u);

}  // namespace gnc::scenario
