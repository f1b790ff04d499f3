#include "gnc/entry_ocp/nominal.hpp"

#include <chrono>
#include <stdexcept>

namespace gnc::entry_ocp {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Solved solve_cold(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& p,
                  const ocp::SolverOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const ConstantBankGuess g = best_constant_bank(pb, p);
  if (!g.reached) throw std::runtime_error("entry problem: no constant-bank flight reaches the terminal altitude");
  Solved s{make_nlp(pb, L, p), {}, 0.0};
  set_constant_bank_start(s.nlp, g);
  s.nlp.enable_scaling(1.0);
  s.solution = ocp::solve(s.nlp, options);
  s.wall_s = seconds_since(t0);
  if (!s.solution.success)
    throw std::runtime_error("entry problem: Ipopt returned " + s.solution.status_name + " after " +
                             std::to_string(s.solution.iterations) + " iterations");
  return s;
}

Solved solve_warm(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& p,
                  const Eigen::VectorXd& start, const ocp::NlpSolution* warm, const ocp::SolverOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Solved s{make_nlp(pb, L, p), {}, 0.0};
  s.nlp.set_start(start);
  s.nlp.enable_scaling(1.0);
  s.solution = ocp::solve(s.nlp, options, warm);
  s.wall_s = seconds_since(t0);
  return s;
}

}  // namespace gnc::entry_ocp
