// The on-board (guidance) model a scenario implies: the nominal atmosphere (builtin nominal
// variant, or the scenario's own table), the scenario's aerodynamic table without
// perturbations, the nominal vehicle, and a non-rotating central-gravity planet
// (Planet::guidance()). The guidance never sees the simulation's perturbations.
#pragma once

#include "gnc/guidance/guidance_model.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

guidance::GuidanceModel make_guidance_model(const scenario::Scenario& s);

}  // namespace gnc::nodes
