// Reading a scenario YAML: every key checked for name, type and range, then the cross-key rules
// (docs/scenario.md). Any problem throws one ScenarioError.
#pragma once

#include <string>
#include <vector>

#include "gnc/scenario/scenario.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::scenario {

// Checks that need knowledge from libraries the scenario library cannot depend on.
struct LoadOptions {
  // The drag tracker's parameter names (e.g. gnc::nodes::tracking_parameter_names()): an
  // unknown name in guidance.tracking.parameters is then an error at its place, with a "did
  // you mean". Empty: any name is accepted.
  std::vector<std::string> tracking_parameter_names;
};

// Reads and validates the file; relative table paths resolve against the file's folder.
Scenario load_scenario(const std::string& path, const LoadOptions& options = {});

// Same from text: file_name_for_messages prefixes every error and gives the default name (its
// stem); relative table paths resolve against base_dir.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name_for_messages,
                        const std::string& base_dir, const LoadOptions& options = {});

}  // namespace gnc::scenario
