// The reference of the drag tracker as functions of energy: D_ref(E), dD_ref/dE, d2D_ref/dE2
// (needed by the control law (3.34)) and the feedforward vertical lift-over-drag
// u_ref(E) = (L/D cos sigma)_ref of the trajectory (for the two-degree-of-freedom blend (6.36)).
// All are natural cubic splines in E over the samples of a msg::ReferenceTrajectory; outside
// the sampled energy range the values are held at the nearest end and the derivatives are zero.
//
// Derivatives, two sources (docs/drag_tracking.md, "Reference"):
//  - Model (the reference carries altitude_m, velocity_mps, flight_path_rad, and a model is
//    given): at every sample i the on-board drag law gives D'_i = D_i q(x_i) (3.25b) and
//    D''_i = a(x_i) + b(x_i) u_i (3.30) with the sample's drag D_i and control u_i; D' and D''
//    are then splines through these values. On the reference the linearising command
//    (-a + D''_ref)/b equals u_ref exactly.
//  - Spline (no states): first and second derivative of the drag spline itself.
#pragma once

#include <cstdint>

#include "gnc/guidance/guidance_model.hpp"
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
  StateSizeMismatch, // altitude_m, velocity_mps, flight_path_rad given but not one per sample
  NotFinite,         // a NaN or infinite sample
  EnergyNotDecreasing,
  DragNotPositive,
};
const char* reference_error_text(ReferenceError e);

// Checks the fields the tracker uses (energy_jkg, drag_mps2, lod_vertical and, if any of them
// is non-empty, altitude_m, velocity_mps, flight_path_rad).
ReferenceError check_reference(const msg::ReferenceTrajectory& ref);

// True if the reference carries the states the model derivatives need.
bool has_states(const msg::ReferenceTrajectory& ref);

enum class DerivativeSource : uint8_t { Spline = 0, Model = 1 };

class ReferenceProfile {
 public:
  ReferenceProfile() = default;
  // ref must pass check_reference. With a model and a reference with states the derivatives
  // come from the model, else from the drag spline.
  // altitude_window_m: the model sampling of the tracker (guidance_model.hpp).
  explicit ReferenceProfile(const msg::ReferenceTrajectory& ref, const GuidanceModel* model = nullptr,
                            double altitude_window_m = 0.0);

  ReferencePoint at(double energy_jkg) const;
  bool empty() const { return drag_.empty(); }
  double energy_min() const { return drag_.x_min(); }
  double energy_max() const { return drag_.x_max(); }
  DerivativeSource derivative_source() const { return source_; }

 private:
  DerivativeSource source_ = DerivativeSource::Spline;
  NaturalSpline drag_;  // over increasing energy
  NaturalSpline lod_;
  NaturalSpline drag_d1_;  // Model source only: D' and D'' through the model values
  NaturalSpline drag_d2_;
};

}  // namespace gnc::guidance
