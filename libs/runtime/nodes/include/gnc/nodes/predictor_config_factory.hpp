// The portable trajectory-update laws' configuration a scenario implies (the scenario's fields
// are the one place of their defaults, docs/scenario.md):
//  - predictor_config: the predictor of the predictor-corrector (mode predictor_corrector and
//    the hybrid's fallback): the on-board model (make_guidance_model) over the scenario's
//    planet (rotation, J2), the stop energy, guidance.trajectory_update.predictor_corrector
//    step_s and ratio_height_m, the attitude loop, entry and target, stop limits, the tracker's
//    lateral configuration and the nominal start;
//  - nominal_start: the scenario's unperturbed entry, factors 1, the attitude loop's initial bank;
//  - predictor_corrector_options: the planner's keys (factor_gain, max_iterations, tolerance_km,
//    altitude_weight);
//  - update_thresholds: the asynchronous trigger's thresholds (trajectory_update.asynchronous).
#pragma once

#include "gnc/scenario/scenario.hpp"
#include "gnc/trajectory_update/predictor_corrector.hpp"
#include "gnc/trajectory_update/update_trigger.hpp"

namespace gnc::nodes {

trajectory_update::PredictorConfig predictor_config(const scenario::Scenario& s);
trajectory_update::PredictorStart nominal_start(const scenario::Scenario& s);
trajectory_update::PredictorCorrectorOptions predictor_corrector_options(const scenario::Scenario& s);
trajectory_update::UpdateThresholds update_thresholds(const scenario::Scenario& s);

}  // namespace gnc::nodes
