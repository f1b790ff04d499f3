// Loading a scenario for a run: the scenario library's full validation (keys, the rules between
// them, the table files) plus the node-level checks (drag-tracker parameter names and
// configuration), the same in the launcher and in every node process. The catalog is left as
// written: the launcher resolves `auto` and checks the file once, before the nodes start
// (catalog_cache::load_resolved_scenario, nodes::check_catalog), and hands the file to every
// node process. Throws scenario::ScenarioError (file:line:column: key: message); places (may be
// null) receives where the keys were given.
#pragma once

#include <string>

#include "gnc/scenario/load.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

scenario::Scenario load_run_scenario(const std::string& path, scenario::KeyPlaces* places = nullptr);

}  // namespace gnc::nodes
