#include "gnc/trajectory_update/energy_anchor.hpp"

namespace gnc::trajectory_update {

bool anchor_energy(msg::ReferenceTrajectory& r, double energy_start_jkg) {
  if (r.energy_jkg.size() < 2) return false;
  const double front = r.energy_jkg.front(), end = r.energy_jkg.back();
  if (!(front > end)) return false;
  const double k = (energy_start_jkg - end) / (front - end);
  if (!(k >= kMinEnergyScale && k <= kMaxEnergyScale)) return false;
  for (double& e : r.energy_jkg) e = end + (e - end) * k;  // the end maps onto itself exactly
  r.energy_jkg.front() = energy_start_jkg;  // exact, whatever the rounding of the map
  return true;
}

}  // namespace gnc::trajectory_update
