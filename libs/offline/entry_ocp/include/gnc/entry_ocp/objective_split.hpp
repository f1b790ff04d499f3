// The four weighted objective terms of (6.16a) at a solution, each integrated exactly as the
// objective is (same RK4 quadrature): w_V J_V, w_H J_H, w_L J_L, w_R J_R. Their sum is f(z, p).
#pragma once

#include <array>

#include "gnc/entry/time_problem.hpp"
#include "gnc/sensitivity/layout.hpp"

namespace gnc::entry_ocp {

struct ObjectiveSplit {
  std::array<double, 4> term{};  // terminal velocity, heat, vertical lift, bank rate
  double total() const { return term[0] + term[1] + term[2] + term[3]; }
  double percent(int k) const { return 100.0 * term[k] / total(); }
};

ObjectiveSplit objective_split(const entry::TimeProblem& problem, const sensitivity::Layout& layout,
                               const Eigen::VectorXd& z, const Eigen::VectorXd& p);

}  // namespace gnc::entry_ocp
