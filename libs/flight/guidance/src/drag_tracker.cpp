#include "gnc/guidance/drag_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace gnc::guidance {

DragTracker::DragTracker(const DragTrackerConfig& config, const GuidanceModel& model)
    : config_(config),
      model_(model),
      base_gains_(tracking_gains(config.omega_per_jkg, config.damping, config.integral_pole_ratio)),
      gains_(base_gains_) {}

ReferenceError DragTracker::set_reference(const msg::ReferenceTrajectory& ref, bool keep_integral) {
  const ReferenceError err = check_reference(ref);
  if (err != ReferenceError::None) return err;
  profile_ = ReferenceProfile(ref, &model_, config_.altitude_window_m);
  ref_seq_ = ref.seq;
  blend_range_ = guidance::blend_range(config_.blend, *std::max_element(ref.drag_mps2.begin(), ref.drag_mps2.end()));
  if (!keep_integral) {  // synchronous mode (Section 6.4): the accumulated error starts anew
    integral_ = 0.0;
    have_previous_ = false;
  }
  return ReferenceError::None;
}

msg::BankCommand DragTracker::step(const msg::NavEstimate& nav) {
  TrackingTerms t;
  t.energy_jkg = nav.energy_jkg;
  t.drag_sensed_mps2 = nav.drag_mps2;

  // Model at the estimated state, scaled by the EKF factors.
  const ModelSample s = model_point(model_, nav.altitude_m, nav.velocity_mps, config_.altitude_window_m);
  t.drag_model_mps2 = nav.drag_factor / nav.mass_factor * s.drag;
  t.lod_model = nav.lift_factor / nav.drag_factor * s.cl / s.point.cd;
  DragLawInput in;
  in.drag = config_.law_uses_sensed_drag ? nav.drag_mps2 : t.drag_model_mps2;
  in.altitude = nav.altitude_m;
  in.velocity = nav.velocity_mps;
  in.flight_path = nav.flight_path_rad;
  in.mu = model_.planet.mu;
  in.radius = model_.planet.radius;
  t.law = drag_law_terms(s.point, in);

  if (has_reference()) {
    t.ref = profile_.at(nav.energy_jkg);
    t.lod_feedforward = t.ref.lod_vertical;
  }
  t.drag_error = nav.drag_mps2 - t.ref.drag_mps2;
  t.drag_error_d1 = t.law.drag_d1 - t.ref.drag_d1;
  t.engaged = has_reference() && nav.drag_mps2 >= config_.engage_drag_mps2 && in.drag > 0.0;
  t.blend_gain = has_reference() ? blend_gain(blend_range_, nav.drag_mps2) : 0.0;

  if (t.engaged && config_.relative_error) {
    // Relative form of (3.31)-(3.34) on z = ln D: z' = D'/D = q, z'' = q' = D''/D - q^2, which is
    // affine in u with slope b/D (3.30). u = l + o with l = (D (z''_ref + q^2) - a)/b and
    // o = D nu_z / b, nu_z = -K_P dz - K_D dz' - K_I J_z (docs/drag_tracking.md).
    const double q = t.law.drag_d1 / in.drag;
    const double q_ref = t.ref.drag_d1 / t.ref.drag_mps2;
    const double z2_ref = t.ref.drag_d2 / t.ref.drag_mps2 - q_ref * q_ref;
    t.error = std::log(nav.drag_mps2 / t.ref.drag_mps2);
    t.error_d1 = q - q_ref;
    t.lod_linearising = (in.drag * (z2_ref + q * q) - t.law.a) / t.law.b;
  } else {
    t.error = t.drag_error;
    t.error_d1 = t.drag_error_d1;
    t.lod_linearising = (-t.law.a + t.ref.drag_d2) / t.law.b;  // l of (6.35)
  }

  // Integral of the error over energy (3.33), trapezoidal between calls; not accumulated while
  // the law is disengaged or the previous command was saturated or its feedback limited
  // (anti-windup).
  if (t.engaged && have_previous_ && !previous_saturated_) {
    integral_ += 0.5 * (t.error + previous_error_) * (nav.energy_jkg - previous_energy_);
  }
  t.drag_error_integral = integral_;

  // Gains constant in energy (Section 3.1.3) up to a time-domain natural frequency cap:
  // omega_t = omega |E-dot| = omega v D (3.40a, 2.21) is limited to max_time_frequency_rad_s.
  t.omega_per_jkg = config_.omega_per_jkg;
  if (t.engaged) {
    const double e_dot = nav.velocity_mps * nav.drag_mps2;
    if (config_.omega_per_jkg * e_dot > config_.max_time_frequency_rad_s) {
      t.omega_per_jkg = config_.max_time_frequency_rad_s / e_dot;
      gains_ = tracking_gains(t.omega_per_jkg, config_.damping, config_.integral_pole_ratio);
    } else {
      gains_ = base_gains_;
    }
  }
  t.nu = -gains_.kp * t.error - gains_.kd * t.error_d1 - gains_.ki * integral_;  // (3.33)
  // o of (6.35): nu/b, or D nu_z/b in the relative form; limited to the feedback authority.
  const double o = (config_.relative_error ? in.drag : 1.0) * t.nu / t.law.b;
  const double o_max = config_.feedback_limit * std::fabs(t.lod_model);
  t.feedback_limited = t.engaged && std::fabs(o) > o_max;
  t.lod_feedback = t.feedback_limited ? std::copysign(o_max, o) : o;
  // (6.36); with s = 0 the linearising part is not used (it may be huge at low drag).
  const double u_blend = t.lod_feedforward +
                         (t.blend_gain > 0.0 ? t.blend_gain * (t.lod_linearising - t.lod_feedforward) : 0.0) +
                         t.lod_feedback;
  t.lod_cmd = t.engaged && std::isfinite(u_blend) ? u_blend : t.lod_feedforward;
  t.bank = bank_magnitude(t.lod_cmd, t.lod_model, config_.bank_min_rad, config_.bank_max_rad);

  // Lateral logic: bank sign from the heading error to the target (Section 3.1.4).
  t.bearing_rad = bearing_to(nav.longitude_rad, nav.latitude_rad, config_.target_longitude_rad,
                             config_.target_latitude_rad);
  t.heading_error_rad = wrap_angle(nav.heading_rad - t.bearing_rad);
  t.deadband_rad = deadband_half_width(config_.deadband, nav.velocity_mps);
  t.bank_sign = sign_logic_.update(t.heading_error_rad, t.deadband_rad);

  if (t.engaged) {
    have_previous_ = true;
    previous_energy_ = nav.energy_jkg;
    previous_error_ = t.error;
    previous_saturated_ = t.bank.saturation != 0 || t.feedback_limited;
  } else {
    have_previous_ = false;
  }
  last_ = t;

  msg::BankCommand cmd;
  cmd.tick = nav.tick;
  cmd.time_s = nav.time_s;
  cmd.bank_cmd_rad = t.bank_sign * t.bank.bank_rad;
  cmd.lod_cmd = t.bank.lod_vertical;
  cmd.drag_ref_mps2 = t.ref.drag_mps2;
  cmd.drag_error_mps2 = t.drag_error;
  cmd.ref_seq = ref_seq_;
  cmd.reversals = sign_logic_.reversals();
  return cmd;
}

}  // namespace gnc::guidance
