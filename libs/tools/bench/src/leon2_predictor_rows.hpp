// The predictor-corrector rows of gnc bench leon2: one update of trajectory-update mode
// predictor_corrector, which is also the hybrid's fallback re-plan (the same
// trajectory_update::PredictorCorrector::update call), on the guidance guest (user mode with
// the icount plugin; PredictorSetup role Planner; one counted interval per UpdateRequest frame:
// decode, re-plan, reply encode) and on the host (thread CPU time of the same updates).
#pragma once

#include <string>
#include <vector>

#include "gnc/bench/leon2_benchmark.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::bench::detail {

struct PredictorRows {
  std::vector<Leon2BenchRow> rows;  // mean and slowest update
  std::string summary;              // the guest's heap, the plans' iterations
};

// s: its predictor keys (guidance.trajectory_update.predictor_corrector) are measured, in mode
// predictor_corrector; updates: how many re-plans.
PredictorRows predictor_rows(scenario::Scenario s, int updates);

}  // namespace gnc::bench::detail
