#include "gnc/feedback_law/norm_weights.hpp"

#include <cmath>

namespace gnc::feedback_law {

std::vector<double> mean_normalised_weights(const std::vector<Eigen::VectorXd>& diagonals) {
  if (diagonals.empty()) return {};
  const Eigen::Index np = diagonals.front().size();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(np);
  for (const Eigen::VectorXd& d : diagonals) {
    const double trace = d.sum();
    if (d.size() != np || !(std::fabs(trace) > 0.0) || !std::isfinite(trace)) return {};
    w += d / std::fabs(trace);  // (5.61)
  }
  w /= static_cast<double>(diagonals.size());
  return std::vector<double>(w.data(), w.data() + np);
}

}  // namespace gnc::feedback_law
