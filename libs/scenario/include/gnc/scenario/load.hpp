// Reading a scenario YAML: every key checked for name, type and range, then the cross-key rules
// (docs/scenario.md). Any problem throws one ScenarioError.
#pragma once

#include <string>

#include "gnc/scenario/scenario.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::scenario {

// Reads and validates the file; relative table paths resolve against the file's folder.
Scenario load_scenario(const std::string& path);

// Same from text: file_name_for_messages prefixes every error and gives the default name (its
// stem); relative table paths resolve against base_dir.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name_for_messages,
                        const std::string& base_dir);

}  // namespace gnc::scenario
