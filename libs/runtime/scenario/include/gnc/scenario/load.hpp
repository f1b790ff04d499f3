// Reading a scenario YAML: every key checked for name, type and range, then the cross-key rules
// (docs/scenario.md). Any problem throws one ScenarioError.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "gnc/scenario/scenario.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::scenario {

// Where the keys of a loaded scenario were given, so that a check made later (e.g. of the
// catalog, in gnc::nodes) reports file:line:column: key like the loader does.
class KeyPlaces {
 public:
  KeyPlaces() = default;
  KeyPlaces(std::string file, std::map<std::string, std::pair<int, int>> places)
      : file_(std::move(file)), places_(std::move(places)) {}
  bool given(const std::string& key) const { return places_.count(key) > 0; }
  // The error at the key if the scenario gave it, else at its nearest given parent section,
  // else at line 1.
  ScenarioError error(const std::string& key, const std::string& message) const;

 private:
  std::string file_;
  std::map<std::string, std::pair<int, int>> places_;  // key path -> (line, column)
};

// Reads and validates the file; relative table paths resolve against the file's folder.
// places (may be null) receives where each key was given.
Scenario load_scenario(const std::string& path, KeyPlaces* places = nullptr);

// Same from text: file_name_for_messages prefixes every error and gives the default name (its
// stem); relative table paths resolve against base_dir.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name_for_messages,
                        const std::string& base_dir, KeyPlaces* places = nullptr);

}  // namespace gnc::scenario
