// Reading the scenario document section by section (fields.hpp): names, types and per-key
// ranges. The rules between keys: validate.hpp.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "gnc/scenario/scenario.hpp"
#include "section_reader.hpp"

namespace gnc::scenario::detail {

// root: the document (a mapping, or null for an all-defaults scenario). Relative paths resolve
// against ctx.base_dir(); default_name is used when the document gives no name.
Scenario read_sections(Context& ctx, const YAML::Node& root, const std::string& default_name);

// The defaults that depend on other keys: atmosphere.blend from a non-nominal variant,
// output.dir from the name (after validate).
void resolve(Scenario& s);

}  // namespace gnc::scenario::detail
