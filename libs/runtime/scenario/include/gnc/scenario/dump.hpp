// The fully resolved scenario (defaults included) as YAML, for a run's output folder;
// parse_scenario of the text gives back an equal Scenario.
#pragma once

#include <string>

#include "gnc/scenario/scenario.hpp"

namespace gnc::scenario {

std::string dump_scenario(const Scenario& s);

}  // namespace gnc::scenario
