// The oracle of a Monte Carlo case (docs/montecarlo.md, "Oracle"): the bank profile that a
// guidance knowing the case's world exactly would fly, and what that profile achieves.
//  1. The optimal-control problem of oracle_problem.hpp, transcribed by multiple shooting (RK4)
//     and solved by Ipopt with exact derivatives as `gnc prepare` solves the entry problem,
//     warm-started from the nominal: the oracle solution of the undispersed world (solve_nominal),
//     whose controls and duration are flown in the case's world from its entry state.
//  2. Its bank profile is turned into the attitude loop's commands (command.hpp) and flown in the
//     simulation's truth (flight.hpp). When that flight does not end within `aim_tolerance_km`
//     inside the limits, the problem is solved again from the nominal's mirror image (the bank
//     accelerations negated: the other lateral sense), since the problem's local minima differ in
//     the sense of the bank reversals; the better of the two flights is kept.
//  3. The transcription's integration error and the loop's residual lag move the flown end point
//     a little from the planned one; from the better start the problem is solved again (warm)
//     with the aim point moved by that error, at most `max_aims` solves from it, and the best
//     flown schedule of all is kept.
//  4. A fallback schedule (the campaign's open-loop nominal bank profile) is flown too and kept
//     when it ends closer while keeping the limits, so the oracle is never worse than it.
#pragma once

#include <string>
#include <vector>

#include "gnc/ocp/ipopt_solver.hpp"
#include "gnc/oracle/flight.hpp"
#include "gnc/oracle/oracle_problem.hpp"
#include "gnc/oracle/world.hpp"

namespace gnc::oracle {

struct OracleOptions {
  int grid_points = 81;
  int arcs = 40;  // of 2 RK4 steps (docs/montecarlo.md, "Oracle": fewer local minima than 20)
  int max_aims = 3;               // solves from the better start, its first one included
  double aim_tolerance_km = 0.05;  // a flown miss below this ends the aiming
  OracleWeights weights;
  ocp::SolverOptions solver = default_solver();

  static ocp::SolverOptions default_solver();
};

// One solve: the problem's solution on its grid.
struct Solution {
  bool success = false;
  std::string status;
  int iterations = 0;
  std::vector<double> tau;  // the control grid
  Eigen::VectorXd z;        // the NLP variables (layout of the transcription)
  double duration_s = 0.0;
  double aim_longitude_rad = 0.0, aim_latitude_rad = 0.0;
  double planned_longitude_rad = 0.0, planned_latitude_rad = 0.0;  // the transcription's end point
};

// The oracle of the undispersed world (a cold solve from a constant-bank start).
Solution solve_nominal(const World& w, const OracleOptions& o = {});

// The OCP warm-started from `start` (its controls and duration), aimed at (lon, lat). Throws
// std::invalid_argument when `start` was solved on another number of arcs than `o.arcs`.
Solution solve(const World& w, const Solution& start, double aim_longitude_rad, double aim_latitude_rad,
               const OracleOptions& o = {});

// The attitude loop's command schedule of a solution (held at its end for 30 s beyond).
std::vector<scenario::BankPoint> schedule_of(const World& w, const Solution& s, const OracleOptions& o = {});

struct Plan {
  std::vector<scenario::BankPoint> schedule;  // to fly open loop (trajectory_update.mode open_loop)
  Flight flight;                              // the oracle's own flight of it
  int solves = 0;
  int iterations = 0;  // Ipopt iterations of all solves
  std::string status;  // of the solve whose flight was kept
  bool mirrored = false;  // that solve came from the mirrored start
  bool fallback = false;  // the fallback schedule was better
  // "oracle: Solve_Succeeded, 2 solves, 41 Ipopt iterations, flown 0.012 km", with " (from the
  // mirrored start)" or " (the fallback schedule)" (the campaign row's message starts with it).
  std::string note() const;
};

Plan plan(const World& w, const Solution& nominal, const OracleOptions& o = {},
          const std::vector<scenario::BankPoint>* fallback = nullptr);

}  // namespace gnc::oracle
