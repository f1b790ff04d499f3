// The short result table `gnc launch` prints.
#pragma once

#include <string>

#include "gnc/nodes/run_log.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::launch {

std::string result_table(const scenario::Scenario& s, const nodes::RunSummary& r, const std::string& transport);

}  // namespace gnc::launch
