// The drag-tracker configuration a scenario implies: defaults of DragTrackerConfig, the target
// of the scenario, and the named parameters of guidance.tracking (docs/drag_tracking.md).
#pragma once

#include <string>
#include <vector>

#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

// Names accepted under guidance.tracking (besides rate_hz).
const std::vector<std::string>& tracking_parameter_names();

// Throws std::invalid_argument naming the key for an unknown name or a configuration that
// check_config refuses.
guidance::DragTrackerConfig make_tracker_config(const scenario::Scenario& s);

}  // namespace gnc::nodes
