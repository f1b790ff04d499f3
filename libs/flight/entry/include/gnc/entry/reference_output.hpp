// The drag tracker's reference from a solution z of the transcribed entry problem (Layout, p):
// at every control grid point tau_i the integrated state (multiple-shooting arcs integrated
// from their nodes), the time t0 + t_d tau_i, the specific energy (2.20), the drag acceleration
// D and the vertical lift-over-drag L/D cos(sigma), both with the perturbation model of p
// (6.16f, 6.16g), and the bank angle sigma. Energy decreases along the arrays for any entry
// flight (dE/dt = -v D < 0, (2.21)). seq, ticks, valid, source and reason are left to the caller.
#pragma once

#include <Eigen/Core>

#include "gnc/entry/time_problem.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/sensitivity/layout.hpp"

namespace gnc::entry {

msg::ReferenceTrajectory reference_from_solution(const TimeProblem& problem, const sensitivity::Layout& layout,
                                                 const Eigen::VectorXd& z, const Eigen::VectorXd& p,
                                                 double t0 = 0.0);

}  // namespace gnc::entry
