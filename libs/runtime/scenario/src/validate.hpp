// The rules between sections of a scenario and the table files (docs/scenario.md), reported at
// the place of the key that was given.
#pragma once

#include "gnc/scenario/scenario.hpp"
#include "section_reader.hpp"

namespace gnc::scenario::detail {

void validate(const Context& ctx, const Scenario& s);

}  // namespace gnc::scenario::detail
