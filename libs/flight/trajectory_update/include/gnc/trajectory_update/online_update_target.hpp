// The terminal target of the online update's parameter p (project decision, docs/two_dof.md
// "Lateral channel"). In the two-degree-of-freedom guidance (Section 6.4) the drag tracker
// flies only the drag and vertical L/D of the adapted trajectory; the cross-range is flown by
// the tracker's own bank reversals towards the real target (Section 3.1.4). With the target
// position a hard equality (6.16d) and sigma(0) free, a cross-range error asks Theta for a
// sigma(0) step of radians late in flight (docs/results/feedback_law.md, theta-scan), which the
// tracker would not fly anyway. So the update keeps the lateral geometry of the reference it
// corrects and takes only the range to go from the estimate:
//   rho    = central angle from the estimated position S to the target T (the true range to go)
//   beta_r = bearing(N_r -> T) - chi_r, the bearing offset of the target from the heading at the
//            start N_r of the reference (its p(r): state on the nominal, same target)
//   T'     = the point at central angle rho from S in the direction chi + beta_r.
// The guidance dynamics (non-rotating, central gravity, no wind) are invariant under rotations
// of the sphere, so from S with heading chi the problem with target T' differs from the
// reference's only in range to go (and h, v, gamma, the model factors, h_f): Theta corrects
// range, altitude and energy, not cross-range.
#pragma once

#include <Eigen/Core>

namespace gnc::trajectory_update {

// Replaces p's target longitude and latitude (entry::kLonf, kLatf), the target T, by T' above.
// p and p_ref are entry parameter vectors (entry::kNumParams); p_ref supplies N_r and chi_r.
// When p's start is p_ref's, T' = T up to rounding.
void keep_reference_crossrange(const Eigen::VectorXd& p_ref, Eigen::VectorXd& p);

// The point at central angle d from (lon, lat) in the initial direction bearing (clockwise
// from north): (lon, lat) of the destination [rad].
void destination(double lon, double lat, double bearing, double d, double& lon_out, double& lat_out);

}  // namespace gnc::trajectory_update
