// The navigation estimate that lies on sample i of a reference trajectory: its time, energy,
// state and bank; everything else (tick, sensed drag and lift, EKF factors) as a default
// NavEstimate has it. For drivers and tests that fly from a point of a plan.
#pragma once

#include <cstddef>

#include "gnc/msg/messages.hpp"

namespace gnc::msg {

inline NavEstimate estimate_at(const ReferenceTrajectory& r, std::size_t i) {
  NavEstimate n;
  n.time_s = r.time_s[i];
  n.altitude_m = r.altitude_m[i];
  n.longitude_rad = r.longitude_rad[i];
  n.latitude_rad = r.latitude_rad[i];
  n.velocity_mps = r.velocity_mps[i];
  n.flight_path_rad = r.flight_path_rad[i];
  n.heading_rad = r.heading_rad[i];
  n.bank_rad = r.bank_rad[i];
  n.energy_jkg = r.energy_jkg[i];
  return n;
}

}  // namespace gnc::msg
