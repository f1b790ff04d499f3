// Settings shared by the entry problem formulations: objective weights (Appendix G) and the
// documented normalisations of the objective terms, the terminal-velocity target and bound,
// and the path-constraint limits (Table 6.2). docs/entry_ocp.md explains every number.
#pragma once

namespace gnc::entry {

// w_V, w_H, w_L, w_R of (6.7) / (6.16a), Table G.1.
struct Weights {
  double terminal_velocity = 1e-3;
  double heat = 1e1;
  double vertical_lift = 5e2;
  double bank_rate = 1e-5;
};

// The thesis does not state the units behind Table G.1. The project's reading (decision,
// docs/entry_ocp.md): every term is divided by a constant fitted once (fixed-point iteration
// on the nominal solution) so that the nominal reproduces the Table G.1 term values
// 0.136 / 0.491 / 0.608 / 0.359:
//   J_V = (v_f - v_target)^2 / terminal_velocity,   v in m/s
//   J_H = int (q / q_ref)^2 dt / heat,    q the heat flux (2.26), q_ref = 1 MW/m^2
//   J_L = int cos^2(sigma) dt / vertical_lift
//   J_R = int (sigma_dot / (1 deg/s))^2 dt / bank_rate
// (t in seconds).
struct Normalisation {
  double heat_flux_ref = 1e6;   // q_ref [W/m^2]
  // Fitted on the 81-point multiple-shooting nominal (docs/entry_ocp.md): J_H, J_L, J_R then
  // take the Table G.1 values; J_V cannot reach 0.136 in this model (its marginal cost is
  // small), the terminal-velocity divisor is fitted instead so that v_f = 441 m/s.
  double terminal_velocity = 4.557;  // [(m/s)^2]
  double heat = 218.68;              // [s]
  double vertical_lift = 72600.0;    // [s]
  double bank_rate = 0.013346;       // [s]
};

// Path-constraint limits, Table 6.2 / (6.16e).
struct PathLimits {
  double heat_flux = 1.6e6;        // [W/m^2]
  double dynamic_pressure = 17e3;  // [Pa]
  double load_factor = 15.0;       // [-]
};

struct ProblemConfig {
  Weights weights;
  Normalisation normalisation;
  PathLimits limits;
  double target_velocity = 430.0;  // v_target of (6.16a) [m/s]
  double max_final_velocity = 450.0;  // v_f <= 450 (6.16d), a bound on the terminal state node
};

}  // namespace gnc::entry
