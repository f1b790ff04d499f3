// The entry optimal-control problem (Problem 6.15, libs/flight/entry) a scenario implies: the on-board
// model of the guidance (make_guidance_model: nominal tables, Table 2.1 capsule) on the planet of
// guidance.trajectory_update.catalog_planet (catalog_planet: non-rotating by default, as the
// thesis states it; or the rotating planet, with or without J2), the default objective and limits of entry::ProblemConfig with the scenario's
// terminal-velocity target, the nominal parameter p0 (the unperturbed entry state and the
// target, (6.12a)) and the target of p. The sensitivity catalog of a scenario is prepared on
// exactly this problem (libs/offline/catalog_cache), and the trajectory-update node runs Theta on it,
// with the online update's options of guidance.trajectory_update.sensitivity.
#pragma once

#include <Eigen/Core>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry/time_problem.hpp"
#include "gnc/trajectory_update/online_update.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

models::Planet catalog_planet(const scenario::Scenario& s);
entry::TimeProblem make_entry_problem(const scenario::Scenario& s);
entry::TerminalTarget entry_target(const scenario::Scenario& s);
Eigen::VectorXd nominal_entry_parameters(const scenario::Scenario& s);
trajectory_update::OnlineUpdateOptions online_update_options(const scenario::Scenario& s);

}  // namespace gnc::nodes
