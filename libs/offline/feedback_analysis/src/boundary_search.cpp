#include "gnc/feedback_analysis/boundary_search.hpp"

#include <cmath>

namespace gnc::feedback_analysis {

Boundary find_boundary(const std::function<bool(double)>& admissible, const BoundaryOptions& o) {
  Boundary b;
  double alpha = o.start;  // line 2
  double diff = INFINITY;  // line 5
  while ((b.fail == 0.0 || diff > o.accuracy) && b.evaluations < o.max_evaluations) {  // line 6
    ++b.evaluations;
    if (admissible(alpha)) b.alpha = alpha;  // lines 9-13
    else b.fail = alpha;
    if (b.fail == 0.0) {
      if (alpha >= o.max_alpha) break;
      alpha *= o.increase;  // line 15
    } else {
      alpha = 0.5 * (b.fail + b.alpha);  // line 17 (towards 0 while nothing succeeded)
    }
    if (b.alpha != 0.0) diff = std::fabs((b.fail - b.alpha) / b.alpha);  // line 20
  }
  return b;
}

}  // namespace gnc::feedback_analysis
