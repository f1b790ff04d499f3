// The drag-tracker configuration a scenario implies: defaults of DragTrackerConfig, the target
// of the scenario, and the parameters given in guidance.tracking.parameters (docs/drag_tracking.md).
#pragma once

#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

// Throws std::invalid_argument naming the key for a configuration that check_config refuses.
guidance::DragTrackerConfig make_tracker_config(const scenario::Scenario& s);

}  // namespace gnc::nodes
