// The transcribed entry problem (Problem 6.15 on a Layout) as an Ipopt-ready OcpNlp with the
// project's bounds: v_f <= max_final_velocity on the terminal state node (6.16d), duration in
// [kMinDuration, kMaxDuration], |sigma_dot| <= kMaxBankRate (never active at a solution: a
// safeguard against wild Newton steps), |sigma| <= kBankStateBound.
#pragma once

#include <string>
#include <vector>

#include "gnc/entry/time_problem.hpp"
#include "gnc/ocp/ipopt_solver.hpp"
#include "gnc/ocp/models_scalar.hpp"
#include "gnc/ocp/ocp_nlp.hpp"

namespace gnc::entry_ocp {

using EntryNlp = ocp::OcpNlp<entry::TimeProblem>;

enum class Method { MultipleShooting, SingleShooting, FullDiscretisation };

constexpr double kMinDuration = 30.0;               // [s]
constexpr double kMaxDuration = 1000.0;             // [s]
constexpr double kMaxBankRate = 0.5;                // [rad/s]
// Bound on the bank state sigma (decision, docs/entry_ocp.md "Bank state bound"): the dynamics
// and the objective are 2 pi-periodic in sigma, so a bound is only a representation limit. At
// +-180 deg it sat exactly at full lift-down, where the optimal bank of the catalog's nominal
// and of its adapted solutions goes: the corrector of Theta then saw that bound become active
// and rejected the update ("active set changed" on x(k, sigma), docs/two_dof.md). 360 deg is
// never reached and never active.
constexpr double kBankStateBound = 2.0 * 3.14159265358979323846;  // [rad]

// "multiple-shooting" | "single-shooting" | "full-discretisation"; throws std::invalid_argument.
Method parse_method(const std::string& name);
const char* method_name(Method m);

// State nodes for a method: multiple shooting `arcs` arcs, single shooting 1, full lu - 1.
sensitivity::Layout make_layout(const std::vector<double>& tau, Method method, int arcs);

EntryNlp make_nlp(const entry::TimeProblem& problem, const sensitivity::Layout& layout, const Eigen::VectorXd& p);

// Tolerances 1e-10 (thesis Section 6.3 uses 1e-12; 1e-10 is ample for the sensitivities and
// twice as fast), Appendix F scaling on, and the final point not projected onto the bounds
// (SolverOptions::honor_original_bounds): projected, a solution on the v_f <= 450 m/s bound
// kept v_f = 450 on the terminal node while its last arc ended at 450 + 4.5e-6 m/s, so G(z0, p0)
// of every such catalog reference had a 4.5e-6 velocity defect.
ocp::SolverOptions solver_options();

}  // namespace gnc::entry_ocp
