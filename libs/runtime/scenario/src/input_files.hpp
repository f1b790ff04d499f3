// The files a scenario names, checked at the door (docs/scenario.md, "Input files"): the tables
// read and checked (gnc::models CSV rules, and covering the flight), the catalog opened (a regular
// file within the size limit; its content is checked by gnc::nodes, which knows the problem).
// Errors are reported at the key that names the file.
#pragma once

#include "gnc/scenario/scenario.hpp"
#include "section_reader.hpp"

namespace gnc::scenario::detail {

void check_input_files(const Context& ctx, const Scenario& s);

}  // namespace gnc::scenario::detail
