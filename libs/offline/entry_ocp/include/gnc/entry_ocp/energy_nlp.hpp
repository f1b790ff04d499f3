// Problem 6.21 (energy domain) on the host: its NLP with the same bounds as the time problem
// (E_d = E_f - E_s in [kMinEnergyDrop, kMaxEnergyDrop]) and a solve started from a time-domain
// solution mapped into energy. The energy grid is the time grid mapped through E(t) (each time
// grid point becomes the energy grid point of the same state), so the steep early phase keeps
// the fine spacing that the time-domain refinement gave it.
#pragma once

#include "gnc/entry/energy_problem.hpp"
#include "gnc/entry_ocp/nominal.hpp"

namespace gnc::entry_ocp {

using EnergyNlp = ocp::OcpNlp<entry::EnergyProblem>;

constexpr double kMinEnergyDrop = -3e7;  // E_d lower bound [J/kg]
constexpr double kMaxEnergyDrop = -1e5;  // E_d upper bound [J/kg]

struct EnergySolved {
  EnergyNlp nlp;
  ocp::NlpSolution solution;
};

EnergyNlp make_energy_nlp(const entry::EnergyProblem& problem, const sensitivity::Layout& layout,
                          const Eigen::VectorXd& p);

// Maps the time solution onto the energy grid and solves; check solution.success.
EnergySolved solve_energy_from_time(const entry::EnergyProblem& problem, const Solved& time_solution,
                                    const Eigen::VectorXd& p, const ocp::SolverOptions& options = solver_options());

}  // namespace gnc::entry_ocp
