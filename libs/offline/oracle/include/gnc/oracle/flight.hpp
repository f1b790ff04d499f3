// The oracle's own flight of a bank command schedule: the simulation's truth
// (sim::EnvironmentSimulation of the case's scenario, CVODE, the attitude loop, the command of each
// tick by scenario::open_loop_bank_deg as the drag-tracking node computes it in mode open_loop),
// stopped like the run (environment_node.cpp) but on the true energy: at the first tick at or
// below the stop energy, else below the altitude floor, else at the maximum time. It differs from
// the campaign's run of the same schedule only where the navigation's noise moves the stop tick.
#pragma once

#include <string>
#include <vector>

#include "gnc/guidance/miss_distance.hpp"
#include "gnc/nodes/run_log.hpp"
#include "gnc/nodes/run_log.hpp"
#include "gnc/oracle/world.hpp"

namespace gnc::oracle {

struct Flight {
  bool reached = false;  // the stop energy was reached
  std::string message;
  guidance::Miss miss;
  nodes::Peaks peaks;
  double time_s = 0.0, altitude_m = 0.0, longitude_rad = 0.0, latitude_rad = 0.0, velocity_mps = 0.0;
  double dynamic_pressure_pa = 0.0, mach = 0.0;

  // Reached, the Table 6.2 peaks and the parachute limit of the world kept.
  bool acceptable(const World& w) const;
};

Flight fly(const World& w, const std::vector<scenario::BankPoint>& schedule);

}  // namespace gnc::oracle
