// The common weights of the nearest-reference norm (thesis (5.61)): the mean of the diagonal
// matrices W(i) of (5.60), each normalised by its trace.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gnc::feedback_law {

// diagonals[i] = diag W(i) (e.g. ocp::ValidityLimits::weights of reference i), all of one size
// with a positive trace. Returns diag W; empty if the input is empty or inconsistent.
std::vector<double> mean_normalised_weights(const std::vector<Eigen::VectorXd>& diagonals);

}  // namespace gnc::feedback_law
