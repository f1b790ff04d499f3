// The rocket-car study of thesis Sections 5.4-5.5: nominal solutions of Problem 5.19 with
// single shooting (RCSS) and full discretisation (RCFD) on the same equidistant RK4 grid with
// linear controls, their parametric sensitivities, and Algorithm 1 for an initial-state
// perturbation in the form of Table 5.1.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gnc/ocp/ipopt_solver.hpp"
#include "gnc/ocp/kkt_point.hpp"
#include "gnc/ocp/ocp_nlp.hpp"
#include "gnc/ocp/sensitivity_analysis.hpp"
#include "gnc/rocket_car/rocket_car.hpp"
#include "gnc/sensitivity/realtime_update.hpp"

namespace gnc::rocket_car {

using Nlp = ocp::OcpNlp<RocketCar>;

// Layout of Problem 5.19 on lu equidistant points with `arcs` shooting arcs
// (1: single shooting, lu - 1: full discretisation).
sensitivity::Layout layout(int lu, int arcs);

// Solver settings used throughout the study (tight: the sensitivities are checked against
// finite differences of re-solved NLPs).
ocp::SolverOptions study_solver_options();

struct Nominal {
  Nlp nlp;
  ocp::NlpSolution solution;
  ocp::KktPoint kkt;
  ocp::SensitivityAnalysis sensitivity;
};

// Solves Problem 5.19 at p and analyses the solution. Start value: u = 0, states from
// integration (scaling of Appendix F off: zero controls give no control scale). Throws
// std::runtime_error naming the Ipopt status when the solve fails.
Nominal solve(int lu, int arcs, const Eigen::VectorXd& p, const ocp::SolverOptions& options = study_solver_options());

// Switching point of the control: the first sign change of u, linearly interpolated in tau.
double switching_tau(const sensitivity::Layout& layout, const Eigen::VectorXd& z);

// Control function u on the grid (lu) and its sensitivities du/dp (lu x np) from dz/dp.
Eigen::VectorXd controls(const sensitivity::Layout& layout, const Eigen::VectorXd& z);
Eigen::MatrixXd control_sensitivities(const sensitivity::Layout& layout, const Eigen::MatrixXd& dzdp);

// Terminal error (r(1) - r_f, v(1) - v_f) of the controls u applied open loop (integrated from
// (r_s, v_s) of p on the grid of `layout`).
Eigen::Vector2d open_loop_terminal_error(const sensitivity::Layout& layout, const Eigen::VectorXd& u,
                                         const Eigen::VectorXd& p);

struct TableRow {  // one line of Table 5.1
  int k = 0;
  double ss_dr_f = 0, ss_dv_f = 0;                    // single shooting |dr_f|, |dv_f|
  double fd_defect_r = 0, fd_defect_v = 0;            // full discretisation ||defects|| per state
  double fd_open_loop_dr_f = 0, fd_open_loop_dv_f = 0;  // FD controls applied open loop
};

struct StudyOptions {
  int grid_points = 101;
  double dr_s = 0.2, dv_s = 0.2;  // initial-state perturbation (5.20)
  int iterations = 8;             // rows of Table 5.1
};

struct StudyResult {
  int grid_points = 0;
  Eigen::VectorXd tau;
  Eigen::VectorXd u_ss, u_fd;
  double switch_tau_ss = 0, switch_tau_fd = 0;
  double objective_ss = 0, objective_fd = 0;
  int iterations_ss = 0, iterations_fd = 0;  // Ipopt iterations
  Eigen::MatrixXd dudp_ss, dudp_fd;  // lu x np
  Eigen::VectorXd dfdp_ss, dfdp_fd;  // (5.71)
  std::vector<TableRow> table;
};

// Table 5.1 is produced with the abort criteria switched off so that all rows exist
// (the thesis table also runs k = 1..8 past convergence).
StudyResult run_study(const StudyOptions& options = {});

std::string to_text(const StudyResult& r);
std::string to_json(const StudyResult& r);

}  // namespace gnc::rocket_car
