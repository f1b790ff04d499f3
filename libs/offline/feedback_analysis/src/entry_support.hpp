// Analysis support for the Mars-entry catalogs of gnc prepare ("mars_entry/time/..."):
// G(z, p) of Problem 6.15 with the scenario's on-board model, parameter names, warm re-solves.
#pragma once

#include "gnc/feedback_analysis/problem_registry.hpp"

namespace gnc::feedback_analysis {

ProblemSupport entry_support();

}  // namespace gnc::feedback_analysis
