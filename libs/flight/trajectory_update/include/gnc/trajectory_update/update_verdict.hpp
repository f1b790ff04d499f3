// The verdict text of a sensitivity update as the trajectory-update node publishes it in
// ReferenceTrajectory.reason: Theta's outcome (sensitivity::to_string of the corrector status,
// e.g. "converged", "iteration limit", "active set changed") followed by the normalised time
// tau of the nearest reference, "iteration limit (tau 0.3120)". The environment node parses it
// back to count the outcomes per run (nodes::UpdateStats, summary guidance.update_outcomes). The
// text is made by verdict_text (OnlineUpdate, which the native node and the LEON2 guest share).
#pragma once

#include <string>

namespace gnc::trajectory_update {

// "OUTCOME (tau X)" with X to 4 decimals; kVerdictTauTag is what separates the two.
constexpr const char* kVerdictTauTag = " (tau ";
std::string verdict_text(const std::string& outcome, double tau);

struct Verdict {
  std::string outcome;  // the text before " (tau ", or the whole text
  double tau = -1.0;    // -1 when the text carries no tau
};
Verdict parse_verdict(const std::string& text);

}  // namespace gnc::trajectory_update
