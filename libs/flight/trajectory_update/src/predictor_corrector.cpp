#include "gnc/trajectory_update/predictor_corrector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gnc/entry/model_adapters.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/rk4.hpp"

namespace gnc::trajectory_update {

namespace {
constexpr double kDeg = models::kDegToRad;
constexpr double kSampleEvery_s = 1.0;
constexpr int kMinSamples = 4;  // guidance::check_reference
constexpr double kAttitudeStep_s = 0.1;  // the attitude loop's sub-step (the tracker's 10 Hz)

using State = models::StateVector<double>;

double clamp(double x, double lo, double hi) { return std::fmin(hi, std::fmax(lo, x)); }

std::string format(const char* fmt, double a, double b, double c, int n) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, n);
  return buf;
}
}  // namespace

PredictorStart predictor_start(const msg::NavEstimate& n) {
  PredictorStart x = kinematic_start(n);
  x.lift_factor = n.lift_factor;
  x.drag_factor = n.drag_factor;
  x.mass_factor = n.mass_factor;
  return x;
}

Predictor::Predictor(const PredictorConfig& c)
    : config_(c), attitude_substeps_(2 * std::max(1L, std::lround(0.5 * c.step_s / kAttitudeStep_s))) {}

double Predictor::energy_jkg(const PredictorStart& x0) const {
  return models::specific_energy(models::Planet::guidance(), x0.altitude_m, x0.velocity_mps);  // (2.20)
}

DesignFlight Predictor::fly(const PredictorStart& x0, double bank_start, double bank_end, bool record) const {
  // The EKF's ratios kD/km and kL/km are those of the start altitude h0; below it their
  // deviation from the model decays as exp(-(h0 - h) / H), H = ratio_height_m: far below, the model.
  const double drag_ratio = x0.drag_factor / x0.mass_factor, lift_ratio = x0.lift_factor / x0.mass_factor;
  auto model_at = [&](double h) {
    const double d = std::exp(-std::fmax(0.0, x0.altitude_m - h) / config_.ratio_height_m);
    return entry::perturbed_model(config_.model, (lift_ratio - 1.0) * d, (drag_ratio - 1.0) * d, 0.0);
  };
  const models::Planet energy_planet = models::Planet::guidance();  // as the navigation computes E
  const models::Vector3<double> calm = models::Vector3<double>::Zero();
  State x;
  x << x0.altitude_m, x0.longitude_rad, x0.latitude_rad, x0.velocity_mps, x0.flight_path_rad, x0.heading_rad;
  const double e0 = energy_jkg(x0), ef = config_.stop_energy_jkg;
  const double dt = config_.step_s;
  const long sample_every = std::lround(kSampleEvery_s / dt) > 0 ? std::lround(kSampleEvery_s / dt) : 1;
  guidance::BankSignLogic sign_logic;
  sign_logic.update(x0.bank_rad < 0.0 ? 1.0 : -1.0, 0.0);  // primed: the first sign is the current one
  // The attitude loop (bank, bank rate, error integral), started at rest at the estimated bank;
  // it depends on the command only, so it is integrated on its own, in sub-steps.
  Eigen::Vector3d att(guidance::wrap_angle(x0.bank_rad), 0.0, 0.0);
  auto attitude = [&](double cmd, const Eigen::Vector3d& a) {
    const guidance::AttitudeRates r = guidance::attitude_rates(config_.attitude, cmd, a[0], a[1], a[2]);
    return Eigen::Vector3d(r.bank_rate, r.bank_accel, r.error);
  };
  const double h_att = dt / attitude_substeps_;

  DesignFlight out;
  msg::ReferenceTrajectory& ref = out.samples;
  double last_sample_e = 1e300;
  const double t_max = config_.max_time_s;
  double t = x0.time_s, e_prev = e0;
  State x_prev = x;
  for (long k = 0; t <= t_max; ++k, t = x0.time_s + k * dt) {
    const double e = models::specific_energy(energy_planet, x[0], x[3]);
    if (e <= ef || x[0] < config_.altitude_floor_m || !(x[3] > 0.0)) {
      const double w = (e_prev == e || e > ef) ? 1.0 : (e_prev - ef) / (e_prev - e);
      const State xf = x_prev + w * (x - x_prev);
      out.reached_energy = e <= ef;
      out.terminal_velocity_mps = xf[3];
      out.miss = guidance::miss_distance({config_.entry_longitude_rad, config_.entry_latitude_rad},
                                         {config_.target_longitude_rad, config_.target_latitude_rad},
                                         config_.target_altitude_m, {xf[1], xf[2]}, xf[0]);
      break;
    }
    // Bank magnitude from the profile, sign from the reversal logic; the command is held over the
    // step and the attitude loop realises it.
    double f = e0 > ef ? (e0 - e) / (e0 - ef) : 1.0;
    f = clamp(f, 0.0, 1.0);
    const double mag = bank_start + (bank_end - bank_start) * f;  // |sigma|(E), linear in energy
    const double bearing = guidance::bearing_to(x[1], x[2], config_.lateral.target_longitude_rad,
                                                config_.lateral.target_latitude_rad);
    const double err = guidance::wrap_angle(x[5] - bearing);
    const int sign = sign_logic.update(err, guidance::deadband_half_width(config_.lateral.deadband, x[3]));
    const double bank = att[0];
    if (record && k % sample_every == 0 && e < last_sample_e) {
      const models::AeroState<double> a = models::aero_state(model_at(x[0]), x, calm);
      append_sample(ref, t, e, a.drag, a.lift, x, bank);
      last_sample_e = e;
    }
    x_prev = x;
    e_prev = e;
    // The realised bank at the RK4 stage times t, t + dt/2 (twice) and t + dt.
    double stage_bank[4] = {bank, 0.0, 0.0, 0.0};
    for (long j = 1; j <= attitude_substeps_; ++j) {
      att = models::rk4_step([&](double, const Eigen::Vector3d& a) { return attitude(sign * mag, a); }, 0.0, att, h_att);
      if (2 * j == attitude_substeps_) stage_bank[1] = stage_bank[2] = att[0];
    }
    stage_bank[3] = att[0];
    int stage = 0;
    x = models::rk4_step(
        [&](double, const State& y) { return models::time_rates(model_at(y[0]), y, stage_bank[stage++], calm); }, t, x,
        dt);
    att[0] = guidance::wrap_angle(att[0]);
  }
  return out;
}

Eigen::Vector2d corrector_residual(const guidance::Miss& m, double altitude_weight) {
  return Eigen::Vector2d(m.downrange_km, altitude_weight * m.altitude_km);
}

PredictorPlan correct_plan(const Predictor& p, const PredictorStart& x0, double guess_start, double guess_end,
                           const CorrectorOptions& o) {
  PredictorPlan plan;
  const double lo = p.lateral().bank_min_rad, hi = p.lateral().bank_max_rad;
  auto residual = [&](const Eigen::Vector2d& q) {
    ++plan.flights;
    const DesignFlight f = p.fly(x0, q[0], q[1], false);
    return Eigen::Vector2d(f.miss.downrange_km, f.miss.altitude_km);
  };
  // (3.49)-(3.52): forward-difference Jacobian and (damped) Newton step, with (sigma_0, sigma_f)
  // in the place of (L_cur, E_nxt) and (downrange, w x altitude) in that of (downrange, crossrange);
  // converged when the unweighted miss (downrange, altitude) is below the tolerance.
  const Eigen::Vector2d guess(clamp(guess_start, lo, hi), clamp(guess_end, lo, hi));
  const BankProfileFit fit =
      fit_bank_profile(residual, guess, lo, hi, o.max_iterations, o.tolerance_km, {1.0, o.altitude_weight});
  const DesignFlight f = p.fly(x0, fit.p[0], fit.p[1], true);
  plan.start_energy_jkg = p.energy_jkg(x0);
  plan.bank_start_rad = fit.p[0];
  plan.bank_end_rad = fit.p[1];
  plan.miss = f.miss;
  plan.iterations = fit.iterations;
  plan.reference = f.samples;
  msg::ReferenceTrajectory& r = plan.reference;
  r.valid = f.reached_energy && static_cast<int>(r.energy_jkg.size()) >= kMinSamples;
  r.source = msg::ReferenceSource::Fixed;  // no new ReferenceSource value: it would change the IDL and wire
  r.iterations = fit.iterations;
  const double residual_km = std::hypot(f.miss.downrange_km, f.miss.altitude_km);
  if (!f.reached_energy)
    r.reason = "predictor-corrector (source Fixed): predicted flight does not reach the stop energy";
  else if (!r.valid)
    r.reason = "predictor-corrector (source Fixed): too close to the stop energy";
  else
    r.reason = format(residual_km <= o.tolerance_km
                          ? "predictor-corrector (source Fixed): converged, residual %.3f km (downrange %.3f km, altitude "
                            "%.3f km), %d iterations"
                          : "predictor-corrector (source Fixed): least squares, residual %.3f km (downrange %.3f km, "
                            "altitude %.3f km), %d iterations",
                      residual_km, f.miss.downrange_km, f.miss.altitude_km, fit.iterations);
  return plan;
}

PredictorCorrector::PredictorCorrector(const PredictorConfig& c, const PredictorCorrectorOptions& o)
    : predictor_(c), options_(o) {}

CorrectorOptions PredictorCorrector::corrector(int max_iterations) const {
  return {max_iterations, options_.tolerance_km, options_.altitude_weight};
}

const PredictorPlan& PredictorCorrector::initial() {
  const PredictorStart& nominal = predictor_.config().nominal_start;
  double best = 1e300, bank = 60 * kDeg;
  int flights = 0;
  for (double b = 20; b <= 160; b += 20) {  // the constant bank with the smallest miss
    const DesignFlight f = predictor_.fly(nominal, b * kDeg, b * kDeg, false);
    ++flights;
    const double r = corrector_residual(f.miss, options_.altitude_weight).norm();
    if (r < best) best = r, bank = b * kDeg;
  }
  plan_ = correct_plan(predictor_, nominal, bank, bank, corrector(kInitialIterations));
  plan_.flights += flights;
  return plan_;
}

PredictorPlan PredictorCorrector::update(const msg::NavEstimate& n) {
  PredictorStart x0 = predictor_start(n);
  // Fading memory on the observable ratios, from the model's 1: r <- r + g (kD/km - r). The
  // current ratio is the local one of a perturbed atmosphere (sines of 10-40 km wavelength, up to
  // 50 %); held for the rest of the flight it over-corrects (docs/predictor_corrector.md).
  drag_ratio_ += options_.factor_gain * (x0.drag_factor / x0.mass_factor - drag_ratio_);
  lift_ratio_ += options_.factor_gain * (x0.lift_factor / x0.mass_factor - lift_ratio_);
  x0.drag_factor = drag_ratio_;
  x0.lift_factor = lift_ratio_;
  x0.mass_factor = 1.0;
  // Warm start: the previous plan's profile evaluated at E_now, its end value kept.
  const double e_now = predictor_.energy_jkg(x0), ef = predictor_.stop_energy_jkg();
  const double span = plan_.start_energy_jkg - ef;
  const double f = span > 0.0 ? clamp((plan_.start_energy_jkg - e_now) / span, 0.0, 1.0) : 1.0;
  const double guess_start = plan_.bank_start_rad + (plan_.bank_end_rad - plan_.bank_start_rad) * f;
  PredictorPlan next =
      correct_plan(predictor_, x0, guess_start, plan_.bank_end_rad, corrector(options_.max_iterations));
  if (next.reference.valid) plan_ = next;  // an invalid plan is published (rejected) but not kept
  return next;
}

}  // namespace gnc::trajectory_update
