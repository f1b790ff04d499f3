// Correction-space boundary search, thesis Appendix H, Algorithm 4: line search with growing
// steps from alpha = start until the feedback law fails, then bisection between the last
// success and the first failure until |fail - success| / success <= accuracy.
#pragma once

#include <functional>

namespace gnc::feedback_analysis {

struct BoundaryOptions {
  double start = 1.0;       // first alpha (Algorithm 4 uses 1)
  double increase = 2.0;    // inc > 1
  double accuracy = 0.05;   // acc, relative (Section 6.3.3: 5 %)
  double max_alpha = 1e30;  // stop growing here (the law never failed)
  int max_evaluations = 200;  // guard: also ends a search whose first step already fails
};

struct Boundary {
  double alpha = 0.0;  // the largest alpha found admissible (success of Algorithm 4; 0: none)
  double fail = 0.0;   // the smallest failing alpha found (0: none up to max_alpha)
  int evaluations = 0;
};

// admissible(alpha) answers whether the law is feasible at p0 + sgn alpha d; the sign is the
// caller's (Algorithm 4 with sgn = +1 gives alpha_max, with sgn = -1 alpha_min (H.2)).
Boundary find_boundary(const std::function<bool(double alpha)>& admissible, const BoundaryOptions& options = {});

}  // namespace gnc::feedback_analysis
