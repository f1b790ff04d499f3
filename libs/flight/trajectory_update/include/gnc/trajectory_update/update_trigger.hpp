// Asynchronous trajectory update (Section 6.4): "a new trajectory is only requested when the
// state error or the total drag error exceed a certain threshold". The trajectory-update node
// keeps one UpdateTrigger for the trajectory the tracker flies (the newest valid one it
// published) and feeds it every navigation estimate from the trajectory's valid_from_tick on.
// Definitions (decision, docs/two_dof.md), with the tracked trajectory's samples interpolated
// linearly in energy (held beyond its ends):
//  - state error: great-circle distance [km] between the estimated position and the
//    trajectory's position at the estimated energy;
//  - total drag error: |int (D - D_ref(E)) dE| / int D_ref(E) dE since the trajectory was
//    accepted (trapezoidal in E between estimates; D the sensed drag), the mean relative drag
//    bias the tracker's integral term has been fighting.
// needs_update() when either exceeds its threshold (UpdateThresholds; the scenario's keys
// trajectory_update.asynchronous.*, nodes::update_thresholds).
#pragma once

#include "gnc/msg/messages.hpp"

namespace gnc::trajectory_update {

struct UpdateThresholds {
  double position_error_km = 0.0;    // km, state error above which a new trajectory is computed
  double drag_error_fraction = 0.0;  // total drag error (a fraction) above which likewise
};

struct TrackingErrors {
  double position_km = 0.0;
  double drag_fraction = 0.0;
};

class UpdateTrigger {
 public:
  explicit UpdateTrigger(const UpdateThresholds& thresholds) : cfg_(thresholds) {}

  // A new tracked trajectory (valid, energy decreasing, with longitude and latitude): the
  // accumulated errors start anew.
  void track(const msg::ReferenceTrajectory& ref);
  // One estimate; ignored before track() or before the trajectory's valid_from_tick.
  void observe(const msg::NavEstimate& nav);

  TrackingErrors errors() const { return errors_; }
  bool needs_update() const;

 private:
  UpdateThresholds cfg_;
  msg::ReferenceTrajectory ref_;
  bool tracking_ = false;
  bool have_previous_ = false;
  double previous_energy_ = 0.0, previous_error_ = 0.0, previous_ref_ = 0.0;
  double error_integral_ = 0.0, ref_integral_ = 0.0;
  TrackingErrors errors_;
};

}  // namespace gnc::trajectory_update
