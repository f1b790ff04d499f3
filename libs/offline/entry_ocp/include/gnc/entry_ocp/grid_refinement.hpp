// Grid refinement of Remark 5.84: the local discretisation error of every RK4 step of the
// transcription is estimated against the 5th-order Runge-Kutta-Fehlberg solution of the same
// step (same start state, same linearly interpolated control), measured in the per-state
// scaled max norm (each state divided by its largest magnitude along the trajectory, the angles
// lon/lat/gamma/chi/sigma by max(that, 1 rad)). The grid is then moved so that every step
// carries the same error (equidistribution): with e_i ~ (d_i h_i)^5, the density
// d_i = e_i^(1/5) / h_i is integrated over tau and the new points are placed at equal
// increments of that integral (the number of points stays the same). Iterated with re-solves
// warm-started from the interpolated previous solution.
#pragma once

#include <vector>

#include "gnc/entry_ocp/nominal.hpp"

namespace gnc::entry_ocp {

// Local error estimate per step (size lu - 1) at a solution z of the layout.
std::vector<double> local_errors(const entry::TimeProblem& problem, const sensitivity::Layout& layout,
                                 const Eigen::VectorXd& z, const Eigen::VectorXd& p);

// New grid of the same size equidistributing the errors (strictly increasing, 0 and 1 kept).
std::vector<double> equidistribute(const std::vector<double>& tau, const std::vector<double>& errors);

// z of `from` mapped onto another layout of the same problem: controls and states interpolated
// linearly in tau from the integrated solution. With tau_start > 0 the solution restricted to
// [tau_start, 1] is mapped onto [0, 1] (5.67-5.69) and the duration scaled by 1 - tau_start
// (5.70); tau_start = 0 copies the duration.
Eigen::VectorXd interpolate_solution(const entry::TimeProblem& problem, const sensitivity::Layout& from,
                                     const Eigen::VectorXd& z, const Eigen::VectorXd& p,
                                     const sensitivity::Layout& to, double tau_start = 0.0);

struct RefinedNominal {
  Solved solved;                  // the solution on the final grid
  std::vector<double> max_error;  // per pass: largest local error (pass 0 = equidistant grid)
  std::vector<double> error_ratio;// per pass: largest / smallest local error
  int passes = 0;
};

// Solves on the equidistant grid, then `passes` times refines and re-solves.
RefinedNominal solve_refined(const entry::TimeProblem& problem, const Eigen::VectorXd& p, const GridOptions& grid,
                             int passes, const ocp::SolverOptions& options = solver_options());

}  // namespace gnc::entry_ocp
