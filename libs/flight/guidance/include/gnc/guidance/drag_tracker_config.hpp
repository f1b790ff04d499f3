// Configuration of the drag tracker (docs/drag_tracking.md). Plain values with documented
// defaults so that the scenario parser can fill it; angles in radians, SI units elsewhere.
#pragma once

#include "gnc/guidance/blend_gain.hpp"
#include "gnc/guidance/lateral_logic.hpp"

namespace gnc::guidance {

struct DragTrackerConfig {
  // Error dynamics in the energy domain (tracking_gains.hpp): natural frequency per J/kg of
  // flight energy, damping ratio, and the integral pole as a fraction of omega.
  double omega_per_jkg = 2.0e-6;
  double damping = 0.7;
  double integral_pole_ratio = 0.25;

  // Error variable of the feedback (3.33): the absolute error dD = D - D_ref of (3.33) as
  // printed (false, default) or the relative error z = ln D - ln D_ref (true; dz' = D'/D -
  // D'_ref/D_ref; docs/drag_tracking.md "Relative drag error": measured worse with the cap).
  bool relative_error = false;

  // Cap of the time-domain natural frequency omega_t = omega v D (3.40a) [rad/s]: above it the
  // energy-domain omega is lowered to cap / (v D) (docs/drag_tracking.md "Time-domain
  // frequency cap"; with the default omega the cap acts from D of about 10 m/s^2 on). A large
  // value keeps the gains constant in energy, as in Section 3.1.3.
  double max_time_frequency_rad_s = 0.1;

  // Authority of the feedback part o of (6.35): |o| <= feedback_limit * (L/D)_m, so that the
  // reference lift u_ref is never fully overridden by the feedback alone; while o is limited
  // the integral is not accumulated (anti-windup). The default 2 never limits (a limit was
  // measured worse, docs/drag_tracking.md).
  double feedback_limit = 2.0;

  // Drag level D in a, b, D' of the law: the sensed drag (true, Appendix D lists D among the
  // measured inputs) or the model drag scaled by the EKF factors (false).
  bool law_uses_sensed_drag = true;

  // Altitude window of the central differences that replace the spline curvature of the
  // atmosphere in the law (guidance_model.hpp); 0: exact spline derivatives.
  double altitude_window_m = 5000.0;

  // Bank-magnitude limits (3.42-3.43 with the margin s of Section 3.1.4).
  double bank_min_rad = 10.0 * 3.14159265358979323846 / 180.0;
  double bank_max_rad = 170.0 * 3.14159265358979323846 / 180.0;

  // Below this sensed drag the law is not engaged (the drag is not sensed meaningfully, a and
  // D' are singular as D -> 0): the command is the reference feedforward u_ref(E) and the
  // integral is not accumulated. Above it the feedback o of (6.35) always acts, and the
  // linearising part l enters with the blend gain s(D) (6.36, blend_gain.hpp).
  double engage_drag_mps2 = 1.0;

  // The gain s(D) of the two-degree-of-freedom blend (6.36).
  BlendConfig blend;

  // Heading-error deadband for bank reversals (Section 3.1.4), narrowing with velocity.
  DeadbandConfig deadband{6.0 * 3.14159265358979323846 / 180.0,   // half-width at high speed
                          1.5 * 3.14159265358979323846 / 180.0,   // half-width at low speed
                          5000.0,                                 // high-speed point [m/s]
                          1500.0};                                // low-speed point [m/s]

  // Parachute-opening target (Table 6.1: 11.3 deg E, 23.3 deg N).
  double target_longitude_rad = 11.3 * 3.14159265358979323846 / 180.0;
  double target_latitude_rad = 23.3 * 3.14159265358979323846 / 180.0;
};

// Empty string if the configuration is usable, else the name of the first bad field.
const char* check_config(const DragTrackerConfig& c);

}  // namespace gnc::guidance
