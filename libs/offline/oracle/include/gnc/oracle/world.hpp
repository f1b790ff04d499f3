// The dispersed world of one campaign case as the oracle knows it (docs/montecarlo.md, "Oracle"):
// exactly the simulation's truth of the scenario (sim::make_truth_model: the entry state with its
// offsets, the mass, the atmosphere with its blend and sine, the aerodynamic sines, the wind, the
// rotating planet with J2), the attitude loop that realises the bank command, the stop energy,
// the target, the path-constraint limits of Table 6.2 and the parachute limit.
#pragma once

#include "gnc/entry/problem_config.hpp"
#include "gnc/models/state.hpp"
#include "gnc/scenario/scenario.hpp"
#include "gnc/guidance/attitude_loop.hpp"
#include "gnc/sim/environment_simulation.hpp"
#include "gnc/sim/wind_profile.hpp"

namespace gnc::oracle {

struct World {
  scenario::Scenario scenario;         // the case as flown (dispersions, seed)
  sim::TruthModel model;               // the simulation's truth
  sim::WindProfile wind;
  guidance::AttitudeLoopConfig attitude;
  models::StateVector<double> entry;   // perturbed entry state (SI, rad)
  double initial_bank_rad = 0.0;       // the attitude loop starts here, at rest
  double step_s = 0.1;                 // the lockstep step: the command is held over it
  double stop_energy_jkg = 0.0;        // (2.20) with the ground-relative speed
  double target_longitude_rad = 0.0, target_latitude_rad = 0.0;
  double target_altitude_m = 0.0, target_velocity_mps = 0.0;
  entry::PathLimits limits;            // Table 6.2
  double chute_limit_pa = 0.0;         // scenario::max_dynamic_pressure_pa
  double altitude_floor_m = 0.0;       // the run ends below it
  double max_time_s = 0.0;
};

// Throws what the model factories throw (unreadable tables).
World make_world(const scenario::Scenario& s);

}  // namespace gnc::oracle
