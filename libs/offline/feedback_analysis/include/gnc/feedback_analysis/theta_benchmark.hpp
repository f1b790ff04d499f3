// Timing of one Theta update (thesis Table 6.6): median and p99 over parameters near the
// nominal, twice on the same samples, interleaved:
//  - fixed work: a fixed number of corrector iterations (tolerance 0, contraction and defect
//    criteria off), so that every sample does the same work (the thesis's 15 iterations);
//  - as flown: the options the trajectory update flies (feedback_law::ThetaOptions{}: tolerance
//    1e-6, the criteria of Section 5.5.3, at most 15 iterates), stopping when converged.
#pragma once

#include <string>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/sensitivity/constraint_function.hpp"

namespace gnc::feedback_analysis {

struct ThetaBenchmarkOptions {
  int samples = 200;
  int corrector_iterations = 15;    // q-steps per update (max_iterations = this + 1 iterates)
  double relative_perturbation = 1e-3;  // of each parameter, times max(|p_j|, 1e-2)
  unsigned long long seed = 1;
  bool cpu_time = true;  // thread CPU time (robust on a shared machine) instead of wall-clock time
};

struct ThetaBenchmark {
  int samples = 0, full_iteration_samples = 0;  // samples that ran all corrector iterations
  int corrector_iterations = 0;
  bool cpu_time = true;
  double update_median_ms = 0, update_p99_ms = 0;
  // medians per part (ms): nearest_search, interpolation, p_step, q_step, constraints
  double nearest_search_ms = 0, interpolation_ms = 0, p_step_ms = 0, q_step_ms = 0, constraints_ms = 0;
  // As flown: update median / p99 / max (ms), corrector iterations, converged (valid) samples.
  double flown_median_ms = 0, flown_p99_ms = 0, flown_max_ms = 0;
  int flown_iterations_median = 0, flown_iterations_max = 0, flown_valid = 0;
  double flown_iterations_mean = 0;
  std::size_t catalog_bytes = 0;
  int references = 0, nz = 0, na_max = 0, np = 0, dense_points = 0;
  std::string problem;
  std::string prepare_wall_time;  // [s] prepare_wall_time(), set by the caller; empty: not recorded
};

ThetaBenchmark benchmark_theta(const feedback_law::Catalog& catalog, const sensitivity::ConstraintFunction& g,
                               std::size_t catalog_bytes, const ThetaBenchmarkOptions& options = {});

// gnc prepare's wall time [s, as text] for the catalog in catalog_file: from its report
// (catalog_file + ".json", "timing_s.total"), else from the catalog's metadata (catalogs prepared
// before the wall times left it); empty when neither records it.
std::string prepare_wall_time(const std::string& catalog_file, const feedback_law::Catalog& catalog);

std::string to_text(const ThetaBenchmark& b);
std::string to_json(const ThetaBenchmark& b);

}  // namespace gnc::feedback_analysis
