// Reading the scenario document section by section: names, types and per-key ranges, plus the
// rules between keys of one section (docs/scenario.md). Cross-section rules: validate.hpp.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "gnc/scenario/scenario.hpp"
#include "section_reader.hpp"

namespace gnc::scenario::detail {

// root: the document (a mapping, or null for an all-defaults scenario). Relative table paths
// resolve against ctx.base_dir(); default_name is used when the document gives no name.
Scenario read_sections(Context& ctx, const YAML::Node& root, const std::string& default_name);

}  // namespace gnc::scenario::detail
