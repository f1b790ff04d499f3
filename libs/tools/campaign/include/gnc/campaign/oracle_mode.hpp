// The campaign mode `oracle` (docs/montecarlo.md, "Oracle"): per case the oracle's plan
// (libs/offline/oracle: the optimal-control problem on the case's exact world, warm-started from the
// nominal oracle solution of the base scenario, with the open-loop nominal schedule as its
// fallback), flown open loop: trajectory_update.mode open_loop with the plan's command schedule.
// prepare solves the cases in worker processes (ocp::run_in_workers) and keeps the schedules by
// case seed; configure looks the case up (and plans it in the calling thread when it was not
// prepared, e.g. a single scenario in a test).
#pragma once

#include <memory>
#include <ostream>
#include <vector>

#include "gnc/campaign/guidance_modes.hpp"

namespace gnc::campaign {

// Solves the nominal oracle problem of `base` now (a few seconds; progress to `progress`).
GuidanceMode make_oracle_mode(const scenario::Scenario& base,
                              std::shared_ptr<const std::vector<scenario::BankPoint>> fallback,
                              std::ostream* progress);

}  // namespace gnc::campaign
