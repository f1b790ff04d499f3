// Loading a scenario for a run: the scenario library's full validation plus the node-level
// checks (drag-tracker parameter names and configuration), the same in the launcher and in
// every node process. The catalog is left as written: the launcher resolves `auto` before the
// nodes start (catalog_cache::load_resolved_scenario) and hands the file to every node process.
// Throws scenario::ScenarioError (file:line:column: key) or std::invalid_argument (naming the
// file and key).
#pragma once

#include <string>

#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

scenario::Scenario load_run_scenario(const std::string& path);

}  // namespace gnc::nodes
