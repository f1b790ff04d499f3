// Solving the entry problem with Ipopt: from the constant-bank guess (nominal) or warm from a
// previous solution on the same layout (sub-problems, re-solves at perturbed p).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gnc/entry_ocp/entry_nlp.hpp"
#include "gnc/entry_ocp/initial_guess.hpp"

namespace gnc::entry_ocp {

struct GridOptions {
  int points = 81;  // l_u
  int arcs = 20;    // multiple-shooting arcs (4 RK4 steps each on 81 points)
  Method method = Method::MultipleShooting;
};

struct Solved {
  EntryNlp nlp;
  ocp::NlpSolution solution;
  double wall_s = 0.0;
};

// Solves NLP(p) on the layout from the constant-bank guess; throws std::runtime_error naming
// the Ipopt status when it fails.
Solved solve_cold(const entry::TimeProblem& problem, const sensitivity::Layout& layout, const Eigen::VectorXd& p,
                  const ocp::SolverOptions& options = solver_options());

// Solves NLP(p) on the layout starting from `start` (primal z and, when `warm` is given, its
// multipliers), scaling computed from the start. Does not throw: check solution.success.
Solved solve_warm(const entry::TimeProblem& problem, const sensitivity::Layout& layout, const Eigen::VectorXd& p,
                  const Eigen::VectorXd& start, const ocp::NlpSolution* warm = nullptr,
                  const ocp::SolverOptions& options = solver_options());

}  // namespace gnc::entry_ocp
