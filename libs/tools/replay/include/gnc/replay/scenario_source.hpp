// The scenario a replayed node runs with: the resolved scenario stored in the recording, or a
// given file, with `--set key.path=value` overrides applied to the YAML tree before the
// scenario library's loader validates it (so a bad key or value is reported like any scenario
// error, with a did-you-mean).
#pragma once

#include <string>
#include <vector>

#include "gnc/scenario/scenario.hpp"

namespace gnc::replay {

// Sets every "a.b.c=value" in the YAML text (value parsed as YAML, so 0.5 stays a number;
// missing maps are created). Throws std::invalid_argument naming the override when it has no
// '=', an empty key, or walks through a non-map.
std::string apply_overrides(const std::string& yaml_text, const std::vector<std::string>& overrides);

struct PreparedScenario {
  scenario::Scenario scenario;
  std::string path;  // the resolved YAML (overrides applied), for node processes
};

// scenario_file: when non-empty, the scenario (loaded and resolved); else recorded_yaml.
// Writes dir/scenario.yaml and loads it as the launcher would (catalog_cache::
// load_resolved_scenario: an `auto` catalog becomes its prepared file before a node starts).
// Throws std::invalid_argument (no scenario, bad override) or scenario::ScenarioError.
PreparedScenario prepare_scenario(const std::string& scenario_file, const std::string* recorded_yaml,
                                  const std::vector<std::string>& overrides, const std::string& dir);

}  // namespace gnc::replay
