// Correction-space analysis along the nominal (thesis Section 6.3.3): at every reference
// p0(i) of T_nom (6.29) and for every unit direction d_j (6.32), the boundary search of
// Algorithm 4 for alpha_max (sgn = +1) and alpha_min (sgn = -1) of Theta(p0(i) + alpha d_j),
// optionally also of the feasible space found by re-solving the NLP (ProblemSupport::resolve).
// Output: CSV and PNG figures like Figures 6.9-6.10 (perturbation against normalised time).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gnc/feedback_analysis/boundary_search.hpp"
#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/feedback_law/theta.hpp"

namespace gnc::feedback_analysis {

struct CorrectionSpaceOptions {
  feedback_law::ThetaOptions theta;  // "admissible" = ThetaResult::valid
  BoundaryOptions boundary;          // start is replaced per direction (below)
  double start_fraction = 1e-3;      // first alpha of direction j: start_fraction * max(|p0_j|, 1)
  int every = 1;                     // analyse every n-th reference
  bool resolve = false;              // also the feasible-space boundary (slow)
  ProblemContext context;            // for the re-solves
};

struct CorrectionPoint {
  int reference = 0;
  double tau = 0.0, time = 0.0;
  int direction = 0;                       // j of d_j (0-based)
  double theta_min = 0.0, theta_max = 0.0;  // alpha_min (<= 0) and alpha_max (>= 0) of Theta
  double feasible_min = 0.0, feasible_max = 0.0;  // of the re-solved NLP (NaN unless resolved)
  int evaluations = 0;
};

struct CorrectionSpace {
  std::string problem;
  std::vector<std::string> names;  // parameter labels
  std::vector<CorrectionPoint> points;
};

// progress(done, total) after each (reference, direction) pair, may be empty.
CorrectionSpace correction_space(const feedback_law::Catalog& catalog, const sensitivity::ConstraintFunction& g,
                                 const CorrectionSpaceOptions& options,
                                 const std::function<void(int, int)>& progress = {});

std::string to_csv(const CorrectionSpace& space);

// Writes DIR/correction_space.csv and, when gnuplot is available, one PNG per group of six
// directions (correction_space_1.png, ...). Returns the files written.
std::vector<std::filesystem::path> write_correction_space(const CorrectionSpace& space, const std::filesystem::path& dir);

}  // namespace gnc::feedback_analysis
