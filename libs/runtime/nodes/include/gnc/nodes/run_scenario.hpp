// Loading a scenario for a run: the scenario library's full validation plus the node-level
// checks (drag-tracker parameter names and configuration), the same in the launcher and in
// every node process. A mode that reads the catalog gets it resolved: `auto` becomes the cache
// file, prepared first if missing (catalog_cache.hpp, progress on stderr). Throws scenario::ScenarioError (file:line:column: key) or
// std::invalid_argument (naming the file and key).
#pragma once

#include <string>

#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

scenario::Scenario load_run_scenario(const std::string& path);

}  // namespace gnc::nodes
