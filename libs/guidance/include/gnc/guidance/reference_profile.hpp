// The reference of the drag tracker as functions of energy: D_ref(E), dD_ref/dE, d2D_ref/dE2
// (needed by the control law (3.34)) and the feedforward vertical lift-over-drag
// u_ref(E) = (L/D cos sigma)_ref of the trajectory (for the two-degree-of-freedom blend (6.36)).
// Both are natural cubic splines in E over the samples of a msg::ReferenceTrajectory; outside
// the sampled energy range the values are held at the nearest end and the derivatives are zero.
#pragma once

#include <cstdint>

#include "gnc/guidance/natural_spline.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::guidance {

struct ReferencePoint {
  double drag_mps2 = 0.0;  // D_ref(E)
  double drag_d1 = 0.0;    // dD_ref/dE [(m/s^2)/(J/kg)]
  double drag_d2 = 0.0;    // d2D_ref/dE2 [(m/s^2)/(J/kg)^2]
  double lod_vertical = 0.0;  // u_ref(E)
};

// Why a reference trajectory is refused (None: accepted).
enum class ReferenceError : uint8_t {
  None = 0,
  NotValid,          // msg.valid == false
  TooFewPoints,      // fewer than 4 samples
  SizeMismatch,      // energy_jkg, drag_mps2, lod_vertical of different lengths
  NotFinite,         // a NaN or infinite sample
  EnergyNotDecreasing,
  DragNotPositive,
};
const char* reference_error_text(ReferenceError e);

// Checks the fields the tracker uses (energy_jkg, drag_mps2, lod_vertical).
ReferenceError check_reference(const msg::ReferenceTrajectory& ref);

class ReferenceProfile {
 public:
  ReferenceProfile() = default;
  // ref must pass check_reference.
  explicit ReferenceProfile(const msg::ReferenceTrajectory& ref);

  ReferencePoint at(double energy_jkg) const;
  bool empty() const { return drag_.empty(); }
  double energy_min() const { return drag_.x_min(); }
  double energy_max() const { return drag_.x_max(); }

 private:
  NaturalSpline drag_;  // over increasing energy
  NaturalSpline lod_;
};

}  // namespace gnc::guidance
