// The fixed reference of trajectory-update mode `fixed`: a classical offline design, used until
// the sensitivity-based update exists and as the "fixed_reference" baseline later.
//
// Method (docs/reference_design.md): fly the nominal entry (unperturbed entry state, nominal
// atmosphere and aerodynamics, nominal mass, no wind, the scenario's planet rotation and J2,
// the attitude loop's lag) with a bank magnitude linear in energy,
//   |sigma|(E) = sigma_0 + (sigma_f - sigma_0) (E_0 - E) / (E_0 - E_f),
// its sign from the drag tracker's own reversal logic (heading-error deadband), at the
// tracker's 10 Hz; and solve for (sigma_0, sigma_f) by Levenberg-Marquardt so that at the stop
// energy E_f the flight is at the target: downrange miss 0 and altitude h_target (both in km,
// equally weighted; when the target is not exactly reachable the least-squares compromise).
// The flight is sampled into a ReferenceTrajectory (drag and vertical L/D against energy and
// the states), keeping only samples of strictly decreasing energy.
#pragma once

#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/guidance/guidance_model.hpp"
#include "gnc/guidance/miss_distance.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/scenario/scenario.hpp"
#include "gnc/trajectory_update/bank_profile.hpp"

namespace gnc::nodes {

struct ReferenceDesign {
  msg::ReferenceTrajectory reference;  // seq 0, valid, source Fixed; the node sets seq/ticks
  double bank_start_deg = 0.0;         // sigma_0
  double bank_end_deg = 0.0;           // sigma_f
  guidance::Miss miss;                           // of the designed flight at E_f
  double terminal_velocity_mps = 0.0;
  int iterations = 0;
  int flights = 0;
};

// One flight of the design model with the linear bank profile; g is the scenario's on-board
// model (make_guidance_model), built once by the caller for all flights of a design.
// The fit of (sigma_0, sigma_f): trajectory_update::fit_bank_profile.
trajectory_update::DesignFlight fly_design(const scenario::Scenario& s, const guidance::GuidanceModel& g,
                                           const guidance::DragTrackerConfig& lateral, double bank_start_rad,
                                           double bank_end_rad, bool record);

ReferenceDesign design_fixed_reference(const scenario::Scenario& s, const guidance::DragTrackerConfig& lateral);

}  // namespace gnc::nodes
