// The per-run tally of the sensitivity updates the environment node keeps from the published
// verdict texts (trajectory_update/update_verdict.hpp; summary guidance.update_outcomes). A
// ground-side count, not flight software: its std::map needs libstdc++'s compiled tree code,
// which a LEON2 image does not link.
#pragma once

#include <map>
#include <string>

#include "gnc/trajectory_update/update_verdict.hpp"

namespace gnc::nodes {

// Per run: the outcomes of the sensitivity updates (Theta's, by reason) and the tau of the
// nearest reference of the last update and of the last accepted one (-1: none).
struct UpdateStats {
  std::map<std::string, unsigned> outcomes;
  unsigned accepted = 0;
  unsigned rejected = 0;
  double tau_last = -1.0;
  double tau_last_accepted = -1.0;
  unsigned tick_last_accepted = 0;  // tick of the estimate the last accepted update used

  void add(const trajectory_update::Verdict& v, bool valid, unsigned computed_tick);
};

}  // namespace gnc::nodes
