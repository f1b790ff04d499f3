// The set-up message of the guest's drag tracker from a scenario: the same configuration and
// on-board model the native drag-tracking node builds (nodes::make_tracker_config,
// nodes::make_guidance_model), as samples: atmosphere densities and sound speeds at its knots,
// aerodynamic CD and CL evaluated at the table's Mach knots (the guest refits the same splines).
#pragma once

#include "gnc/scenario/scenario.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bridge {

wire::TrackerSetup make_tracker_setup(const scenario::Scenario& s);

}  // namespace gnc::bridge
