// The numeric predictor-corrector trajectory update (trajectory_update.mode predictor_corrector,
// thesis Section 3.2.2, docs/predictor_corrector.md).
//
// Predictor: the on-board model (PredictorConfig::model: nominal tables) with the navigation's EKF
// factors applied as the entry problem applies them (C_D x drag_factor / mass_factor, C_L x
// lift_factor / mass_factor, entry/model_adapters.hpp; the node passes fading-memory averages
// of the two ratios, predictor_corrector.factor_gain per update), each ratio's deviation from 1
// decaying below the start altitude h0 as exp(-(h0 - h) / ratio_height_m), over the model's planet (the
// scenario's rotation and J2, as the fixed design flies), no wind, integrated by RK4 with step_s from the estimated
// state down to the stop energy E_f (energy (2.20) as the navigation computes it). The bank
// magnitude is linear in energy from the start energy E_now,
//   |sigma|(E) = sigma_0 + (sigma_f - sigma_0) (E_now - E) / (E_now - E_f),
// its sign from the tracker's reversal logic (guidance::BankSignLogic, heading-error deadband)
// evaluated every step and primed with the sign of the current bank; the command is held over a
// step and realised by the attitude loop (guidance::attitude_rates, started at rest at the
// estimated bank), integrated on its own in 0.1 s sub-steps since it depends on the command only.
//
// Corrector: (sigma_0, sigma_f) solve downrange miss = 0 and altitude = target altitude at E_f,
// the altitude residual weighted by predictor_corrector.altitude_weight w
// (fit_bank_profile: Levenberg-Marquardt, forward-difference 2x2 Jacobian), i.e. the Taylor
// step (3.49)-(3.51) with (sigma_0, sigma_f) in the place of (L_cur, E_nxt), warm-started from the
// previous plan's profile evaluated at E_now, clamped to the tracker's bank limits. An
// unreachable target gives the least-squares compromise of (downrange, w x altitude), published
// with its residual: w < 1 gives up altitude (inside the parachute corridor) before range.
//
// Portable (std + Eigen): configured by PredictorConfig and PredictorCorrectorOptions, which
// the runtime fills from the scenario (nodes/predictor_config_factory.hpp); the native
// trajectory-update node and the LEON2 guest run these same classes.
#pragma once

#include <Eigen/Core>

#include "gnc/guidance/attitude_loop.hpp"
#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/guidance/guidance_model.hpp"
#include "gnc/guidance/miss_distance.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/trajectory_update/bank_profile.hpp"

namespace gnc::trajectory_update {

// Where a prediction starts: the estimated state, bank and EKF factors.
struct PredictorStart {
  double time_s = 0.0;                                            // s
  double altitude_m = 0.0, longitude_rad = 0.0, latitude_rad = 0.0;  // m, rad, rad
  double velocity_mps = 0.0, flight_path_rad = 0.0, heading_rad = 0.0;  // m/s, rad, rad
  double bank_rad = 0.0;                                          // rad, the realised bank
  double lift_factor = 1.0, drag_factor = 1.0, mass_factor = 1.0;  // the EKF's kL, kD, km
};
// The time, state and bank of a message with the fields of msg::NavEstimate / msg::TruthState,
// factors 1.
template <class StateMessage>
PredictorStart kinematic_start(const StateMessage& m) {
  PredictorStart x;
  x.time_s = m.time_s;
  x.altitude_m = m.altitude_m;
  x.longitude_rad = m.longitude_rad;
  x.latitude_rad = m.latitude_rad;
  x.velocity_mps = m.velocity_mps;
  x.flight_path_rad = m.flight_path_rad;
  x.heading_rad = m.heading_rad;
  x.bank_rad = m.bank_rad;
  return x;
}
// The navigation estimate with its EKF factors.
PredictorStart predictor_start(const msg::NavEstimate& n);

// What the predictor flies and where to (the defaults are the scenario's keys: nodes::predictor_config).
struct PredictorConfig {
  guidance::GuidanceModel model;          // the on-board model; its planet: the scenario's rotation and J2
  double stop_energy_jkg = 0.0;           // J/kg, E_f where a prediction ends
  double step_s = 0.0;                    // s, the RK4 step
  double ratio_height_m = 0.0;            // m, H of the EKF ratios' decay below the start altitude
  guidance::AttitudeLoopConfig attitude;  // the bank loop that realises the command
  double entry_longitude_rad = 0.0, entry_latitude_rad = 0.0;    // rad, the downrange origin
  double target_longitude_rad = 0.0, target_latitude_rad = 0.0;  // rad, the target
  double target_altitude_m = 0.0;         // m, the target altitude at E_f
  double max_time_s = 0.0;                // s, a prediction ends after this time
  double altitude_floor_m = 0.0;          // m, or below this altitude
  guidance::DragTrackerConfig lateral;    // the tracker's bank limits, reversal deadband and target
  PredictorStart nominal_start;           // the unperturbed entry, factors 1, the initial bank
};

class Predictor {
 public:
  explicit Predictor(const PredictorConfig& c);
  // One predicted flight; miss and terminal velocity at E_f, samples (1 s) when record.
  DesignFlight fly(const PredictorStart& x0, double bank_start_rad, double bank_end_rad, bool record) const;
  double stop_energy_jkg() const { return config_.stop_energy_jkg; }
  double energy_jkg(const PredictorStart& x0) const;
  const guidance::DragTrackerConfig& lateral() const { return config_.lateral; }
  const PredictorConfig& config() const { return config_; }

 private:
  PredictorConfig config_;
  long attitude_substeps_;  // per step, even (the RK4 midpoint is a sub-step boundary)
};

struct PredictorPlan {
  msg::ReferenceTrajectory reference;  // valid, source Fixed, reason; the node sets seq/ticks
  double start_energy_jkg = 0.0;       // J/kg, E_now
  double bank_start_rad = 0.0;         // rad, sigma_0 at E_now
  double bank_end_rad = 0.0;           // rad, sigma_f at E_f
  guidance::Miss miss;                 // of the predicted flight at E_f
  int iterations = 0;
  int flights = 0;
};

// The corrector's residual at E_f [km]: (downrange miss, altitude_weight x altitude miss).
Eigen::Vector2d corrector_residual(const guidance::Miss& m, double altitude_weight);

struct CorrectorOptions {
  int max_iterations = 6;
  double tolerance_km = 0.05;    // km, converged when |(downrange, altitude)| is below
  double altitude_weight = 1.0;  // w of the altitude residual
};

// The plan from x0 by the corrector, started at (guess_start, guess_end) [rad].
PredictorPlan correct_plan(const Predictor& p, const PredictorStart& x0, double guess_start_rad, double guess_end_rad,
                           const CorrectorOptions& o);

// The planner's choices (the defaults are the scenario's keys: nodes::predictor_corrector_options).
struct PredictorCorrectorOptions {
  double factor_gain = 0.0;      // fading-memory gain per update on the EKF ratios kD/km, kL/km (1: no memory)
  int max_iterations = 0;        // Levenberg-Marquardt iterations per update
  double tolerance_km = 0.0;     // km, the corrector stops when the miss (downrange, altitude) is below
  double altitude_weight = 0.0;  // weight of the altitude residual against the downrange one (both km)
};

// The node's planner: the first plan from the nominal entry, then one per update, each warm-
// started from the previous plan.
class PredictorCorrector {
 public:
  PredictorCorrector(const PredictorConfig& c, const PredictorCorrectorOptions& o);
  // From the nominal start: the best constant bank of a coarse scan (20..160 deg), then the
  // corrector with up to 30 iterations (as design_fixed_reference).
  const PredictorPlan& initial();
  // From the navigation estimate, warm-started from the last valid plan; a valid result becomes
  // the last plan. The predictor flies with the fading-memory ratios (factor_gain), km = 1.
  PredictorPlan update(const msg::NavEstimate& n);
  const PredictorPlan& last() const { return plan_; }
  const Predictor& predictor() const { return predictor_; }

  static constexpr int kInitialIterations = 30;

 private:
  CorrectorOptions corrector(int max_iterations) const;  // the options' tolerance and weight

  Predictor predictor_;
  PredictorCorrectorOptions options_;
  PredictorPlan plan_;
  double drag_ratio_ = 1.0, lift_ratio_ = 1.0;  // fading memory of kD/km and kL/km
};

}  // namespace gnc::trajectory_update
