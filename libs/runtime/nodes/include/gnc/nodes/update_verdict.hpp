// The verdict text of a sensitivity update as the trajectory-update node publishes it in
// ReferenceTrajectory.reason: Theta's outcome (sensitivity::to_string of the corrector status,
// e.g. "converged", "iteration limit", "active set changed") followed by the normalised time
// tau of the nearest reference, "iteration limit (tau 0.3120)". The environment node parses it
// back to count the outcomes per run (UpdateStats, summary guidance.update_outcomes). The text
// is made by trajectory_update::verdict_text (the update the native node and the LEON2 guest share).
#pragma once

#include <map>
#include <string>

#include "gnc/trajectory_update/online_update.hpp"

namespace gnc::nodes {

using trajectory_update::verdict_text;

struct Verdict {
  std::string outcome;  // the text before " (tau ", or the whole text
  double tau = -1.0;    // -1 when the text carries no tau
};
Verdict parse_verdict(const std::string& text);

// Per run: the outcomes of the sensitivity updates (Theta's, by reason) and the tau of the
// nearest reference of the last update and of the last accepted one (-1: none).
struct UpdateStats {
  std::map<std::string, unsigned> outcomes;
  unsigned accepted = 0;
  unsigned rejected = 0;
  double tau_last = -1.0;
  double tau_last_accepted = -1.0;
  unsigned tick_last_accepted = 0;  // tick of the estimate the last accepted update used

  void add(const Verdict& v, bool valid, unsigned computed_tick);
};

}  // namespace gnc::nodes
