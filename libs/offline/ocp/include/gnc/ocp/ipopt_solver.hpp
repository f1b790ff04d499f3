// Ipopt adapter: solves an Nlp with the exact Hessian and MUMPS, optional warm start, and
// reports every non-success status by name. The options file ipopt.opt in the working
// directory is NOT read (Initialize("")), so runs do not depend on where they start.
#pragma once

#include <Eigen/Core>
#include <string>

#include "gnc/ocp/nlp.hpp"

namespace gnc::ocp {

struct SolverOptions {
  double tol = 1e-10;               // Ipopt tol (scaled NLP error)
  double constr_viol_tol = 1e-10;   // unscaled constraint violation
  double dual_inf_tol = 1e-8;       // unscaled dual infeasibility
  int max_iter = 500;
  double acceptable_tol = 1e-6;     // Ipopt's "acceptable" level (its defaults) ...
  int acceptable_iter = 15;         // ... reached this many times in a row ends the solve
  int print_level = 0;              // 0 quiet, 5 Ipopt default
  bool use_scaling = true;          // the Nlp's scaling (Appendix F) if it provides one
  // Ipopt relaxes every bound by bound_relax_factor (1e-8, relative) while it solves; with
  // honor_original_bounds it then moves the final point back onto the bounds, which leaves a
  // constraint through an active bounded variable violated by up to 1e-8 |bound| (4.5e-6 for
  // v_f <= 450 m/s). false keeps the point Ipopt converged to (constraints within
  // constr_viol_tol, bounds within the relaxation).
  bool honor_original_bounds = true;
};

struct NlpSolution {
  bool success = false;    // Solve_Succeeded only
  int status = 0;          // Ipopt ApplicationReturnStatus
  std::string status_name; // e.g. "Solve_Succeeded", "Infeasible_Problem_Detected"
  Eigen::VectorXd z;       // primal solution
  Eigen::VectorXd lambda;  // constraint multipliers, L = f + lambda^T g
  Eigen::VectorXd z_L;     // lower-bound multipliers (>= 0)
  Eigen::VectorXd z_U;     // upper-bound multipliers (>= 0)
  double f = 0.0;
  int iterations = 0;
};

const char* ipopt_status_name(int status);

// Solves nlp. With `warm` (a previous solution of the same size) the primal and dual start
// values are taken from it (warm_start_init_point).
NlpSolution solve(Nlp& nlp, const SolverOptions& options, const NlpSolution* warm = nullptr);

}  // namespace gnc::ocp
