// Algorithm 2 (offline phase of Theta) for the entry problem:
//  1. the nominal NLP(p0) on the refined grid (Remark 5.84);
//  2. T_nom: `references` grid points of T_u spread evenly over [0, tnom_end] (T_nom in T_u);
//  3. for each tau(i) in T_nom the sub-problem OCP(5.49)(p0(i)), p0(i) = (0, 0, 0, x*(tau(i)),
//     target) (5.52): because time is normalised (5.67) and the duration is free, it is the SAME
//     NLP (same layout) at another parameter, warm-started from the nominal restricted to
//     [tau(i), 1] and mapped onto [0, 1] (5.68, 5.69), t_d(i) = t_d (1 - tau(i)) (5.70);
//  4. its KKT sensitivities dz/dp, dz/dq (ocp::analyse) and validity limits / weights (5.60),
//     and the activation data of the v_f <= max_final_velocity bound (bound_activation.hpp); a
//     sub-problem after the first whose analysis fails (a singular KKT matrix (5.8), a
//     degenerate active set) is left out of T_nom and listed in Preparation::left_out (none in
//     the thesis's non-rotating problem; on the rotating planet with J2, 5 of 60, tau 0.57-0.65);
//  5. the common norm weights (5.61) and the feedback_law::Catalog.
// Sub-problems run in `jobs` worker processes (fork: Debian's Ipopt 3.11 has no MUMPS mutex,
// so Ipopt must not run in two threads of one process); every sub-problem depends only on the
// nominal, so the result is bit-identical for any number of jobs.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "gnc/entry_ocp/grid_refinement.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/ocp/sensitivity_analysis.hpp"
#include "gnc/ocp/validity_limits.hpp"

namespace gnc::entry_ocp {

struct PrepareOptions {
  GridOptions grid;
  int refine_passes = 2;
  int references = 60;     // |T_nom|
  double tnom_end = 0.8;   // last tau(i) <= tnom_end (later sub-problems, under ~50 s to go, get ill-posed)
  int jobs = 2;
  // Keep mu0, dmu/dp, dmu/dq in the catalog (Remark 5.31 deactivation test online); without
  // them the catalog is about 40 % smaller (feedback_law::Catalog::with_multipliers).
  bool multipliers = true;
  ocp::SolverOptions solver = solver_options();
};

struct SubProblem {
  int grid_index = 0;     // tau(i) = tau[grid_index] of the nominal grid
  double tau = 0.0;
  Eigen::VectorXd p0;
  ocp::NlpSolution solution;
  ocp::SensitivityAnalysis analysis;
  ocp::ValidityLimits limits;
  double solve_s = 0.0;
};

// A sub-problem left out of T_nom: its tau and why its sensitivity analysis failed.
struct LeftOut {
  double tau = 0.0;
  std::string reason;
};

struct Preparation {
  RefinedNominal nominal;
  std::vector<SubProblem> subproblems;  // the analysed ones: T_nom of the catalog
  std::vector<LeftOut> left_out;
  feedback_law::Catalog catalog;
  double nominal_s = 0.0, subproblems_s = 0.0, wall_s = 0.0;
};

// Grid indices of T_nom (ascending, first 0, distinct).
std::vector<int> nominal_reference_indices(const std::vector<double>& tau, int references, double tnom_end);

// The nominal solution restricted to [tau_i, 1] and mapped onto the same layout (5.67-5.70).
Eigen::VectorXd restricted_start(const entry::TimeProblem& problem, const sensitivity::Layout& layout,
                                 const Eigen::VectorXd& z, const Eigen::VectorXd& p, double tau_i);

// Runs Algorithm 2. `progress` (may be null) gets a line per finished sub-problem with an ETA.
// Throws std::runtime_error naming the sub-problem when a solve fails or the analysis of the
// first (tau 0) does.
Preparation prepare(const entry::TimeProblem& problem, const Eigen::VectorXd& p0, const PrepareOptions& options,
                    std::ostream* progress);

}  // namespace gnc::entry_ocp
