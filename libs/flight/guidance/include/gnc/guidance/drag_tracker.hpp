// The drag tracker (Section 3.1): energy-domain feedback linearisation of the drag dynamics
// (3.30-3.34) with PID on the drag error, bank magnitude with saturation (3.41-3.43) and bank
// reversals on a heading-error deadband (Section 3.1.4). Called at 10 Hz with the navigation
// estimate; the integral over energy uses the energy difference between calls (trapezoidal).
//
// Model values and the EKF factors (NavEstimate): the law evaluates the on-board model at the
// estimated state (altitude derivatives smoothed, guidance_model.hpp). The drag level D of
// a, b, D' (3.25, 3.30) is the sensed drag (default, config.law_uses_sensed_drag) or the model
// drag D_m = (drag_factor / mass_factor) D_model(h, v); the bank magnitude (3.41) uses the model
// lift-over-drag (L/D)_m = (lift_factor / drag_factor) C_L/C_D(M) (the mass cancels). The error
// dD = D_sensed - D_ref uses the sensed drag (IMU), dD' = D' - D'_ref the model rate at that
// drag level (Section 3.1.5).
//
// The commanded vertical L/D is the two-degree-of-freedom blend (6.36) of the split (6.35):
// u = u_ref + s(D) (l - u_ref) + o with the linearising part l = (-a + D''_ref)/b, the
// feedback part o = nu/b, the reference's vertical L/D u_ref(E) and the gain s(D) of
// blend_gain.hpp (one at half the reference's peak drag). Below config.engage_drag_mps2 the
// command is u_ref alone.
// No dynamic allocation in step(); set_reference() copies the reference into splines.
#pragma once

#include <cstdint>

#include "gnc/guidance/bank_magnitude.hpp"
#include "gnc/guidance/drag_law.hpp"
#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/guidance/guidance_model.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/guidance/reference_profile.hpp"
#include "gnc/guidance/tracking_gains.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::guidance {

// Everything step() computed, for logging, tests and the later feedforward blend.
struct TrackingTerms {
  double energy_jkg = 0.0;
  ReferencePoint ref;              // D_ref, D'_ref, D''_ref, u_ref at the energy
  double drag_sensed_mps2 = 0.0;
  double drag_model_mps2 = 0.0;    // D_m
  double lod_model = 0.0;          // (L/D)_m
  DragLawTerms law;                // D'_m, a, b
  double drag_error = 0.0;         // dD
  double drag_error_d1 = 0.0;      // dD'
  double error = 0.0;              // the feedback's error: dz = ln(D/D_ref) (relative form) or dD
  double error_d1 = 0.0;           // its energy derivative: D'/D - D'_ref/D_ref or dD'
  double drag_error_integral = 0.0;  // J: integral of `error` over energy
  double omega_per_jkg = 0.0;      // natural frequency of the step (after the time-domain cap)
  double nu = 0.0;                 // (3.33) on `error`
  bool feedback_limited = false;   // |o| was limited to the feedback authority
  double lod_linearising = 0.0;    // l of (6.35)
  double lod_feedback = 0.0;       // o of (6.35)
  double lod_feedforward = 0.0;    // u_ref(E)
  double blend_gain = 0.0;         // s(D) of (6.36)
  double lod_cmd = 0.0;            // u before saturation: (6.36) when engaged, else u_ref
  bool engaged = false;            // feedback active (reference present, sensed drag >= engage level)
  BankMagnitude bank;              // |sigma| and the vertical L/D after saturation
  double bearing_rad = 0.0;        // to the target
  double heading_error_rad = 0.0;
  double deadband_rad = 0.0;
  int bank_sign = 0;
};

class DragTracker {
 public:
  // config must pass check_config; model is copied.
  DragTracker(const DragTrackerConfig& config, const GuidanceModel& model);

  // Accepts a reference that passes check_reference (else returns the reason and keeps the
  // current one). A new reference resets the drag-error integral (synchronous mode, Section
  // 6.4) unless keep_integral (asynchronous mode). The blend range follows the new
  // reference's peak drag.
  ReferenceError set_reference(const msg::ReferenceTrajectory& ref, bool keep_integral = false);

  // One guidance step. Without a reference the command is lift-neutral (u = 0, |sigma| = 90
  // deg) with the lateral sign logic running.
  msg::BankCommand step(const msg::NavEstimate& nav);

  const TrackingTerms& last() const { return last_; }
  bool has_reference() const { return !profile_.empty(); }
  uint32_t reference_seq() const { return ref_seq_; }
  const ReferenceProfile& reference() const { return profile_; }
  const DragTrackerConfig& config() const { return config_; }
  const BlendRange& blend_range() const { return blend_range_; }
  const TrackingGains& gains() const { return gains_; }  // of the last step
  double drag_error_integral() const { return integral_; }
  int32_t reversals() const { return sign_logic_.reversals(); }

 private:
  DragTrackerConfig config_;
  GuidanceModel model_;
  TrackingGains base_gains_;  // at omega_per_jkg
  TrackingGains gains_;       // of the last step (capped time-domain frequency)
  ReferenceProfile profile_;
  uint32_t ref_seq_ = 0;
  BlendRange blend_range_;
  BankSignLogic sign_logic_;
  double integral_ = 0.0;
  // Previous step, for the trapezoidal integral over energy.
  bool have_previous_ = false;
  double previous_energy_ = 0.0;
  double previous_error_ = 0.0;
  bool previous_saturated_ = false;
  TrackingTerms last_;
};

}  // namespace gnc::guidance
