// `gnc bench leon2 [CATALOG]`: a table like the thesis's Table 6.6 (Section 6.5.2): each guidance
// computation as host time, instructions executed on the LEON2 guest (QEMU user mode with the
// icount plugin, scripts/leon2/plugin) and the estimated LEON2 time at 80 MHz (the cycle model
// scripts/leon2/cycle-model.txt), beside the thesis's LEON2 column.
// Measured: one drag-tracking step (the guest's whole handling of a StepRequest frame: decode,
// reference selection, DragTracker::step, reply encode) on the mpl_nominal reference with a 3 %
// drag offset; with a catalog, one Theta update with 15 corrector iterations (tolerance 0,
// contraction/defect criteria off) and its parts, on the guest (theta_on_guest.hpp); one
// predictor-corrector re-plan (mode predictor_corrector, and the hybrid's fallback) on the
// guidance guest with the scenario's predictor keys.
#pragma once

#include <string>
#include <vector>

namespace gnc::bench {

struct Leon2BenchRow {
  std::string computation;
  double host_us = -1.0;        // < 0: not measured
  double instructions = -1.0;   // mean per call on the guest
  double leon2_ms = -1.0;       // estimated at 80 MHz
  double thesis_leon2_ms = -1.0;  // Table 6.6 (< 0: no entry)
  std::string note;
};

struct Leon2Benchmark {
  std::vector<Leon2BenchRow> rows;
  std::string guest;  // how the guest ran
  int calls = 0;
};

// scenario: the scenario whose tracker, reference (and entry problem) are measured; calls: steps
// measured; theta_samples: Theta updates (catalog given) and predictor-corrector re-plans measured.
Leon2Benchmark benchmark_leon2(const std::string& scenario_path, const std::string& catalog, int calls,
                               int theta_samples = 5);
std::string to_text(const Leon2Benchmark& b);

}  // namespace gnc::bench
