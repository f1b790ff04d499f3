// Re-anchoring a partially corrected trajectory in energy (docs/two_dof.md, "Partial steps").
// A partial step's trajectory starts at p_r + a (p - p_r), not at the estimate: at the
// vehicle's energy its drag is the drag of a vehicle further along (a slow entry: lower, in
// denser air), and the energy-domain tracker dives to meet it. The energy axis is therefore
// mapped affinely so that it starts at the estimate's energy and still ends where it ended (the
// target energy); drag, L/D and the states are kept, sample for sample.
#pragma once

#include "gnc/msg/messages.hpp"

namespace gnc::trajectory_update {

// The map is applied only for a scale k = (energy_start - E_end) / (E_front - E_end) within
// [kMinEnergyScale, kMaxEnergyScale]; otherwise (a degenerate or a far-off reference) r is left
// unchanged and false is returned.
inline constexpr double kMinEnergyScale = 0.5;
inline constexpr double kMaxEnergyScale = 2.0;

bool anchor_energy(msg::ReferenceTrajectory& r, double energy_start_jkg);

}  // namespace gnc::trajectory_update
