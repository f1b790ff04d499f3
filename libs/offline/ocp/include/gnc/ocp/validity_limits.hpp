// Limits of validity of a sensitivity analysis (thesis Section 5.5.4): for each parameter
// separately, the interval in which the active set stays constant to first order,
// (5.33)-(5.38), the maximal deviation (5.39) and the diagonal weights of the
// nearest-reference norm (5.60).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "gnc/ocp/sensitivity_analysis.hpp"

namespace gnc::ocp {

struct ValidityLimits {
  Eigen::VectorXd lower, upper;  // A^(j)(p0) = [lower_j, upper_j] (5.37), +-infinity if unlimited
  Eigen::VectorXd delta_max;     // (5.39), +infinity if unlimited
  Eigen::VectorXd weights;       // diagonal of W (5.60)
  // What sets each limit: constraint index m of g, or ng + i for the bound of variable i; -1 none.
  std::vector<int> lower_cause, upper_cause;
};

// c_fraction sets c of (5.60) for unlimited parameters: c = c_fraction * min_j 1/delta_max_j
// (1 when no parameter is limited); it must lie in ]0, 1[ so that 0 < c < min_j 1/delta_max_j.
ValidityLimits validity_limits(const KktPoint& point, const SensitivityAnalysis& analysis,
                               double c_fraction = 0.5);

}  // namespace gnc::ocp
