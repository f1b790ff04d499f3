// The numeric predictor-corrector (docs/predictor_corrector.md): the predictor against the truth
// simulation, the corrector from a perturbed state, the node's update slots, the scenario keys.
#include "gnc/trajectory_update/predictor_corrector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "gnc/bus/in_process_bus.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/guidance/reference_profile.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/msg/reference_sample.hpp"
#include "gnc/guidance/miss_distance.hpp"
#include "gnc/nodes/predictor_config_factory.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/nodes/trajectory_update_node.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/load.hpp"
#include "gnc/sim/environment_simulation.hpp"

using namespace gnc;
namespace tu = gnc::trajectory_update;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kDefaultAltitudeWeight = 1.0;  // docs/scenario.md
constexpr double kDefaultRatioHeight_m = 5000.0;

using msg::estimate_at;  // the estimate at sample i of a plan (factors 1)

// The scenario's predictor flying the tracker configuration lateral, and its planner.
tu::Predictor predictor(const scenario::Scenario& s, const guidance::DragTrackerConfig& lateral) {
  tu::PredictorConfig c = nodes::predictor_config(s);
  c.lateral = lateral;
  return tu::Predictor(c);
}
tu::PredictorCorrector planner(const scenario::Scenario& s) {
  return tu::PredictorCorrector(nodes::predictor_config(s), nodes::predictor_corrector_options(s));
}

scenario::Scenario pc_scenario() {
  return scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_predictor_corrector.yaml");
}

struct TruthEnd {
  msg::TruthState mid;  // the state at t_mid
  guidance::Miss miss;     // at the stop energy, interpolated linearly in energy
};

// The CVODE truth (nominal scenario: nominal tables, no wind) flown with a constant bank
// magnitude, its sign from the tracker's reversal logic at 10 Hz (lateral's deadband).
TruthEnd fly_truth(const scenario::Scenario& s, const guidance::DragTrackerConfig& lateral, double bank_rad,
                   double t_mid) {
  sim::EnvironmentSimulation sim(s);
  guidance::BankSignLogic sign;
  const double ef = scenario::stop_energy_jkg(s);
  TruthEnd out;
  msg::TruthState prev = sim.truth();
  while (true) {
    const msg::TruthState t = sim.truth();
    if (std::fabs(t.time_s - t_mid) < 1e-9) out.mid = t;
    if (t.energy_jkg <= ef) {
      const double w = (prev.energy_jkg - ef) / (prev.energy_jkg - t.energy_jkg);
      const double lon = prev.longitude_rad + w * (t.longitude_rad - prev.longitude_rad);
      const double lat = prev.latitude_rad + w * (t.latitude_rad - prev.latitude_rad);
      const double h = prev.altitude_m + w * (t.altitude_m - prev.altitude_m);
      out.miss = guidance::miss_distance({s.entry.longitude_deg * kDeg, s.entry.latitude_deg * kDeg},
                                      {s.target.longitude_deg * kDeg, s.target.latitude_deg * kDeg},
                                      s.target.altitude_m, {lon, lat}, h);
      return out;
    }
    prev = t;
    const double bearing =
        guidance::bearing_to(t.longitude_rad, t.latitude_rad, lateral.target_longitude_rad, lateral.target_latitude_rad);
    const int sg = sign.update(guidance::wrap_angle(t.heading_rad - bearing),
                               guidance::deadband_half_width(lateral.deadband, t.velocity_mps));
    sim.step(sg * bank_rad);
  }
}
}  // namespace

// Predictor against the truth simulation: the truth flown at a constant 30 deg bank (no
// reversals: the deadband is opened wide), the prediction started from its state at 100 s with
// the same bank (settled by then). Downrange, crossrange and
// altitude at the stop energy agree within 0.05 km (measured: a few metres, the 1 s RK4 step
// against CVODE at rtol 1e-12); the 0.1 s step is not worse.
TEST(PredictorCorrector, PredictorAgreesWithTruthSimulation) {
  const scenario::Scenario s = pc_scenario();
  guidance::DragTrackerConfig c = nodes::make_tracker_config(s);
  c.deadband.width_high_rad = c.deadband.width_low_rad = 3.0;
  const TruthEnd truth = fly_truth(s, c, 30 * kDeg, 100.0);
  ASSERT_NEAR(truth.mid.time_s, 100.0, 1e-9);
  const tu::Predictor p1 = predictor(s, c);
  const tu::DesignFlight f1 = p1.fly(tu::kinematic_start(truth.mid), 30 * kDeg, 30 * kDeg, false);
  scenario::Scenario fine = s;
  fine.guidance.trajectory_update.predictor_corrector.step_s = 0.1;
  const tu::DesignFlight f01 = predictor(fine, c).fly(tu::kinematic_start(truth.mid), 30 * kDeg, 30 * kDeg, false);
  std::printf("downrange / crossrange / altitude: truth %.4f / %.4f / %.4f km; predicted (1 s) %.4f / %.4f / %.4f km, "
              "(0.1 s) %.4f / %.4f / %.4f km\n",
              truth.miss.downrange_km, truth.miss.crossrange_km, truth.miss.altitude_km, f1.miss.downrange_km,
              f1.miss.crossrange_km, f1.miss.altitude_km, f01.miss.downrange_km, f01.miss.crossrange_km,
              f01.miss.altitude_km);
  ASSERT_TRUE(f1.reached_energy);
  EXPECT_GT(std::fabs(truth.miss.downrange_km), 5.0);  // a real miss, not the target by construction
  EXPECT_NEAR(f1.miss.downrange_km, truth.miss.downrange_km, 0.05);
  EXPECT_NEAR(f1.miss.crossrange_km, truth.miss.crossrange_km, 0.05);
  EXPECT_NEAR(f1.miss.altitude_km, truth.miss.altitude_km, 0.05);
  EXPECT_LE(std::fabs(f01.miss.downrange_km - truth.miss.downrange_km),
            std::fabs(f1.miss.downrange_km - truth.miss.downrange_km) + 0.005);
}

// The EKF's drag ratio below the start altitude (ratio_height_m H): the truth with C_D x 1.2
// (aerodynamics.cd_scale) at a constant 30 deg bank, no reversals, and the predictor started
// from its state at 100 s with drag factor 1.2. With H = 1e7 m (the ratio held for the rest of
// the flight) the prediction is the C_D x 1.2 truth's (within 0.1 km); with H = 1 m the ratio is
// gone within metres below h0 and the prediction is nearly that of drag factor 1 (34.92 against
// 35.04 km: above h0, in the loft after 100 s, the ratio stays whole); the default H lies between
// (measured: truth 8.455, H 1e7 m 8.461, H 5 km 17.24 km).
TEST(PredictorCorrector, EkfRatioDecaysBelowTheStartAltitude) {
  scenario::Scenario s = pc_scenario();
  guidance::DragTrackerConfig c = nodes::make_tracker_config(s);
  c.deadband.width_high_rad = c.deadband.width_low_rad = 3.0;
  scenario::Scenario dense = s;
  dense.aerodynamics.cd_scale = 1.2;
  const TruthEnd truth_dense = fly_truth(dense, c, 30 * kDeg, 100.0);
  tu::PredictorStart x0 = tu::kinematic_start(truth_dense.mid);
  x0.drag_factor = 1.2;
  auto predicted = [&](double h) {
    scenario::Scenario p = s;
    p.guidance.trajectory_update.predictor_corrector.ratio_height_m = h;
    return predictor(p, c).fly(x0, 30 * kDeg, 30 * kDeg, false).miss.downrange_km;
  };
  const double held = predicted(1e7), gone = predicted(1.0), decayed = predicted(kDefaultRatioHeight_m);
  x0.drag_factor = 1.0;
  const double factor_one = predictor(s, c).fly(x0, 30 * kDeg, 30 * kDeg, false).miss.downrange_km;
  std::printf("downrange: truth C_D x 1.2 %.3f km, predicted H 1e7 m %.3f, H 1 m %.3f (factor 1: %.3f), H %.0f m %.3f\n",
              truth_dense.miss.downrange_km, held, gone, factor_one, kDefaultRatioHeight_m, decayed);
  EXPECT_GT(std::fabs(truth_dense.miss.downrange_km - factor_one), 1.0);  // the ratio matters
  EXPECT_NEAR(held, truth_dense.miss.downrange_km, 0.1);
  EXPECT_NEAR(gone, factor_one, 0.2);  // the ratio stays whole above h0 (the loft after 100 s): 0.13 km
  EXPECT_GT(decayed, std::fmin(held, gone));
  EXPECT_LT(decayed, std::fmax(held, gone));
}

// The same with the tracker's reversal logic (the scenario's deadband) on a 60 deg bank, started
// at 40 s: the predictor flies the reversals through the simulation's attitude loop, integrated
// on its own in 0.1 s sub-steps and started at rest; measured 0.03 km downrange (a bank moving at
// the loop's rate limit instead gave 0.69 km), bound 0.2 km (docs/predictor_corrector.md).
TEST(PredictorCorrector, PredictorWithReversalsAgreesWithTruthSimulation) {
  const scenario::Scenario s = pc_scenario();
  const guidance::DragTrackerConfig c = nodes::make_tracker_config(s);
  const TruthEnd truth = fly_truth(s, c, 60 * kDeg, 40.0);
  const tu::DesignFlight f = predictor(s, c).fly(tu::kinematic_start(truth.mid), 60 * kDeg, 60 * kDeg, false);
  std::printf("with reversals: downrange / crossrange / altitude: truth %.3f / %.3f / %.3f km; predicted %.3f / %.3f / %.3f km\n",
              truth.miss.downrange_km, truth.miss.crossrange_km, truth.miss.altitude_km, f.miss.downrange_km,
              f.miss.crossrange_km, f.miss.altitude_km);
  EXPECT_NEAR(f.miss.downrange_km, truth.miss.downrange_km, 0.2);
  EXPECT_NEAR(f.miss.crossrange_km, truth.miss.crossrange_km, 0.2);
  EXPECT_NEAR(f.miss.altitude_km, truth.miss.altitude_km, 0.05);
}

// The corrector from a perturbed mid-flight state (-100 m/s, -0.2 deg longitude, 5 % more drag
// than the model): the uncorrected profile misses by more than 10 km, the corrected one by less
// than the tolerance, and an independent re-flight of the returned profile reproduces the miss.
TEST(PredictorCorrector, CorrectorDrivesThePredictedMissToZero) {
  scenario::Scenario s = pc_scenario();
  s.guidance.trajectory_update.predictor_corrector.factor_gain = 1.0;  // the predictor flies this estimate's factors
  tu::PredictorCorrector pc = planner(s);
  const tu::PredictorPlan& first = pc.initial();
  ASSERT_TRUE(first.reference.valid) << first.reference.reason;
  EXPECT_LT(std::hypot(first.miss.downrange_km, first.miss.altitude_km), s.guidance.trajectory_update.predictor_corrector.tolerance_km);
  const msg::ReferenceTrajectory& r = first.reference;
  msg::NavEstimate n = estimate_at(r, 60);  // 60 s after entry
  n.longitude_rad -= 0.2 * kDeg;
  n.velocity_mps -= 100.0;
  n.drag_factor = 1.05;
  const tu::PredictorStart x0 = tu::predictor_start(n);
  const double e_now = pc.predictor().energy_jkg(x0);
  const double f = (first.start_energy_jkg - e_now) / (first.start_energy_jkg - pc.predictor().stop_energy_jkg());
  const double guess = first.bank_start_rad + (first.bank_end_rad - first.bank_start_rad) * f;
  const tu::DesignFlight before = pc.predictor().fly(x0, guess, first.bank_end_rad, false);
  const tu::PredictorPlan plan = pc.update(n);
  std::printf("before %.2f km downrange; after %.4f km downrange, %.4f km altitude, %d iterations, %d flights; %s\n",
              before.miss.downrange_km, plan.miss.downrange_km, plan.miss.altitude_km, plan.iterations, plan.flights,
              plan.reference.reason.c_str());
  EXPECT_GT(std::fabs(before.miss.downrange_km), 10.0);
  ASSERT_TRUE(plan.reference.valid) << plan.reference.reason;
  EXPECT_LT(std::hypot(plan.miss.downrange_km, plan.miss.altitude_km), s.guidance.trajectory_update.predictor_corrector.tolerance_km);
  const tu::DesignFlight again = pc.predictor().fly(x0, plan.bank_start_rad, plan.bank_end_rad, false);
  EXPECT_EQ(again.miss.downrange_km, plan.miss.downrange_km);
  // The reference the tracker gets: accepted, from E_now down, sampled at 1 s.
  EXPECT_EQ(guidance::check_reference(plan.reference), guidance::ReferenceError::None);
  EXPECT_NEAR(plan.reference.energy_jkg.front(), e_now, 1e-6 * e_now);
  EXPECT_NEAR(plan.reference.time_s[1] - plan.reference.time_s[0], 1.0, 1e-9);
  // Its drag is the sensed drag the model predicts: 5 % above the nominal model's.
  EXPECT_GT(plan.reference.drag_mps2.front(), 0.0);
  EXPECT_NE(plan.reference.reason.find("converged"), std::string::npos);
}

// The fading memory of the EKF ratios (factor_gain g): each update flies r <- r + g (kD/km - r)
// from r = 1, with km = 1. A planner with g = 0.1 fed factors (kL, kD, km) publishes exactly the
// plans of a planner with g = 1 (no memory) fed the filtered ratios computed here by hand, update
// after update; and the ratio, not the factors, is what counts (km scales both).
TEST(PredictorCorrector, FadingMemoryOfTheEkfRatios) {
  scenario::Scenario s = pc_scenario();
  s.guidance.trajectory_update.predictor_corrector.factor_gain = 0.1;
  scenario::Scenario raw = s;
  raw.guidance.trajectory_update.predictor_corrector.factor_gain = 1.0;
  tu::PredictorCorrector filtered = planner(s), by_hand = planner(raw);
  const msg::ReferenceTrajectory r = filtered.initial().reference;
  by_hand.initial();
  double rd = 1.0, rl = 1.0;
  const double kd[3] = {1.30, 0.90, 1.20}, kl[3] = {1.10, 0.95, 1.25}, km[3] = {0.80, 1.10, 0.70};
  for (int k = 0; k < 3; ++k) {
    msg::NavEstimate n = estimate_at(r, 40 + 10 * k);
    n.drag_factor = kd[k];
    n.lift_factor = kl[k];
    n.mass_factor = km[k];
    rd += 0.1 * (kd[k] / km[k] - rd);
    rl += 0.1 * (kl[k] / km[k] - rl);
    msg::NavEstimate h = n;
    h.drag_factor = rd;
    h.lift_factor = rl;
    h.mass_factor = 1.0;
    const tu::PredictorPlan a = filtered.update(n), b = by_hand.update(h);
    ASSERT_TRUE(a.reference.valid) << a.reference.reason;
    EXPECT_EQ(a.bank_start_rad, b.bank_start_rad) << "update " << k;
    EXPECT_EQ(a.bank_end_rad, b.bank_end_rad) << "update " << k;
    EXPECT_EQ(a.miss.downrange_km, b.miss.downrange_km) << "update " << k;
    EXPECT_EQ(a.reference.drag_mps2, b.reference.drag_mps2) << "update " << k;
  }
  // After three updates: 1 + 0.081 (1.625 - 1) + 0.09 (0.818 - 1) + 0.1 (1.714 - 1) = 1.106, far
  // from the last ratio 1.714.
  EXPECT_NEAR(rd, 1.0 + 0.1 * 0.9 * 0.9 * (1.625 - 1.0) + 0.1 * 0.9 * (0.9 / 1.1 - 1.0) + 0.1 * (1.2 / 0.7 - 1.0), 1e-12);
}

// An unreachable target (the state 60 s in, 3 deg of longitude, about 180 km, short) gives the least-squares
// compromise, published valid with its residual in the reason.
TEST(PredictorCorrector, UnreachableTargetIsTheLeastSquaresCompromise) {
  const scenario::Scenario s = pc_scenario();
  tu::PredictorCorrector pc = planner(s);
  const msg::ReferenceTrajectory& r = pc.initial().reference;
  msg::NavEstimate n = estimate_at(r, 60);
  n.longitude_rad -= 3.0 * kDeg;
  const tu::PredictorPlan plan = pc.update(n);
  std::printf("%s\n", plan.reference.reason.c_str());
  ASSERT_TRUE(plan.reference.valid) << plan.reference.reason;
  EXPECT_GT(std::hypot(plan.miss.downrange_km, plan.miss.altitude_km), 1.0);
  EXPECT_NE(plan.reference.reason.find("least squares, residual"), std::string::npos);
}

namespace {
// The smallest weighted residual |(downrange, w x altitude)| over a 4 deg grid of (sigma_0,
// sigma_f) within the tracker's bank limits: the corrector's independent reference.
double scanned_minimum(const tu::Predictor& p, const tu::PredictorStart& x0, double w) {
  const double lo = p.lateral().bank_min_rad, hi = p.lateral().bank_max_rad;
  double best = 1e300;
  for (double s0 = lo; s0 <= hi + 1e-12; s0 += 4 * kDeg)
    for (double sf = lo; sf <= hi + 1e-12; sf += 4 * kDeg)
      best = std::fmin(best, tu::corrector_residual(p.fly(x0, s0, sf, false).miss, w).norm());
  return best;
}

// A plan from the nominal plan's state at time_s with dv [m/s] and dlon [deg] added.
struct CorrectorCase {
  scenario::Scenario s = pc_scenario();
  tu::PredictorCorrector pc = planner(s);
  tu::PredictorStart x0;
  tu::PredictorPlan first;
  CorrectorCase(std::size_t time_s, double dv, double dlon) {
    first = pc.initial();
    msg::NavEstimate n = estimate_at(first.reference, time_s);
    n.velocity_mps += dv;
    n.longitude_rad += dlon * kDeg;
    x0 = tu::predictor_start(n);
  }
  tu::PredictorPlan plan(double w) const {
    return tu::correct_plan(pc.predictor(), x0, first.bank_start_rad, first.bank_end_rad, {30, 0.05, w});
  }
};
}  // namespace

// The target 0.25 deg of longitude (about 15 km) further from the nominal plan's state at 100 s:
// the best plan holds sigma_0 at the lower bank limit (full lift-up) and moves sigma_f. The
// corrector holds the bound and steps in sigma_f alone (active set); its plan is the scan's
// minimum (within 0.1 km) and meets the range. The clamped two-parameter step crept along the
// bound instead: 1.61 km residual (downrange -1.59 km) after 30 iterations, the scan 0.51 km.
TEST(PredictorCorrector, CorrectorHoldsABankAtItsLimitAndMovesTheOther) {
  const CorrectorCase c(100, 0.0, -0.25);
  const tu::PredictorPlan plan = c.plan(1.0);
  const double scan = scanned_minimum(c.pc.predictor(), c.x0, 1.0);
  std::printf("downrange %.3f km, altitude %.3f km, sigma_0 %.2f deg, sigma_f %.2f deg, %d iterations; scan %.3f km\n",
              plan.miss.downrange_km, plan.miss.altitude_km, plan.bank_start_rad / kDeg, plan.bank_end_rad / kDeg,
              plan.iterations, scan);
  ASSERT_TRUE(plan.reference.valid) << plan.reference.reason;
  EXPECT_EQ(plan.bank_start_rad, c.pc.predictor().lateral().bank_min_rad);
  EXPECT_LT(std::hypot(plan.miss.downrange_km, plan.miss.altitude_km), scan + 0.1);
  EXPECT_LT(std::fabs(plan.miss.downrange_km), 0.1);
}

// The weight of the altitude residual (predictor_corrector.altitude_weight w) on a target out of
// reach in range and altitude together (the nominal plan's state at 120 s, 100 m/s slower): with
// equal weights the compromise gives up range for altitude (measured -0.094 km downrange, 0.509
// km altitude); with w = 0.1 it gives up altitude instead (-0.001, 0.526). Each plan is the
// scan's minimum of its own weighted residual.
TEST(PredictorCorrector, AltitudeWeightTradesAltitudeForRange) {
  const CorrectorCase c(120, -100.0, 0.0);
  const tu::PredictorPlan equal = c.plan(1.0), weighted = c.plan(0.1);
  std::printf("w 1: downrange %.3f km, altitude %.3f km; w 0.1: downrange %.3f km, altitude %.3f km; %s\n",
              equal.miss.downrange_km, equal.miss.altitude_km, weighted.miss.downrange_km, weighted.miss.altitude_km,
              weighted.reference.reason.c_str());
  ASSERT_TRUE(equal.reference.valid && weighted.reference.valid);
  EXPECT_GT(std::fabs(equal.miss.downrange_km), 0.05);  // equal weights give up range
  EXPECT_LT(std::fabs(weighted.miss.downrange_km), std::fabs(equal.miss.downrange_km) / 10.0);
  EXPECT_GT(weighted.miss.altitude_km, equal.miss.altitude_km);
  EXPECT_LT(tu::corrector_residual(equal.miss, 1.0).norm(), scanned_minimum(c.pc.predictor(), c.x0, 1.0) + 0.02);
  EXPECT_LT(tu::corrector_residual(weighted.miss, 0.1).norm(), scanned_minimum(c.pc.predictor(), c.x0, 0.1) + 0.02);
  EXPECT_NE(weighted.reference.reason.find("least squares, residual"), std::string::npos);
}

// The node: the start plan (seq 1, ticks 0/0), then one plan per update slot k (every 100 ticks)
// with computed_tick k and valid_from_tick k + 1 (latency 0.1 s), each acknowledged with the
// count including it; no plan between slots.
TEST(PredictorCorrector, NodePublishesOnUpdateSlots) {
  const scenario::Scenario s = pc_scenario();
  bus::InProcessBus bus;
  std::vector<msg::ReferenceTrajectory> refs;
  std::vector<msg::NodeStatus> statuses;
  bus.subscribe(msg::Topic::ReferenceTrajectory,
                [&](const msg::Message& m) { refs.push_back(std::get<msg::ReferenceTrajectory>(m)); });
  bus.subscribe(msg::Topic::NodeStatus, [&](const msg::Message& m) { statuses.push_back(std::get<msg::NodeStatus>(m)); });
  nodes::TrajectoryUpdateNode node(s, bus);
  node.start();
  bus.run();
  ASSERT_EQ(refs.size(), 1u);
  EXPECT_EQ(refs[0].seq, 1u);
  EXPECT_EQ(refs[0].computed_tick, 0u);
  EXPECT_EQ(refs[0].valid_from_tick, 0u);
  ASSERT_TRUE(refs[0].valid) << refs[0].reason;
  const msg::ReferenceTrajectory first = refs[0];
  for (uint32_t k = 0; k <= 200; ++k) {  // the nominal flight's own states (sampled at 1 s)
    msg::NavEstimate n = estimate_at(first, k / 10);
    n.tick = k;
    bus.publish(n);
    bus.run();
  }
  ASSERT_EQ(refs.size(), 3u);
  for (uint32_t j = 1; j < 3; ++j) {
    EXPECT_EQ(refs[j].seq, j + 1);
    EXPECT_EQ(refs[j].computed_tick, 100u * j);
    EXPECT_EQ(refs[j].valid_from_tick, 100u * j + 1);
    EXPECT_TRUE(refs[j].valid) << refs[j].reason;
    EXPECT_EQ(guidance::check_reference(refs[j]), guidance::ReferenceError::None);
  }
  ASSERT_EQ(statuses.size(), 3u);  // Ready, then the two slot acknowledgements
  EXPECT_EQ(statuses[1].tick, 100u);
  EXPECT_EQ(statuses[1].refs_published, 2u);
  EXPECT_EQ(statuses[2].tick, 200u);
  EXPECT_EQ(statuses[2].refs_published, 3u);
}

// Scenario keys: read, defaulted, dumped and read back; a bad value names file, line and key.
TEST(PredictorCorrector, ScenarioKeys) {
  const scenario::Scenario s = pc_scenario();
  EXPECT_EQ(s.guidance.trajectory_update.mode, scenario::UpdateMode::PredictorCorrector);
  EXPECT_STREQ(scenario::to_string(s.guidance.trajectory_update.mode), "predictor_corrector");
  EXPECT_EQ(s.guidance.trajectory_update.predictor_corrector.step_s, 1.0);
  EXPECT_EQ(s.guidance.trajectory_update.predictor_corrector.max_iterations, 6u);
  EXPECT_EQ(s.guidance.trajectory_update.predictor_corrector.tolerance_km, 0.05);
  EXPECT_EQ(s.guidance.trajectory_update.predictor_corrector.factor_gain, 0.1);
  EXPECT_EQ(s.guidance.trajectory_update.predictor_corrector.altitude_weight, kDefaultAltitudeWeight);
  EXPECT_EQ(s.guidance.trajectory_update.predictor_corrector.ratio_height_m, kDefaultRatioHeight_m);
  EXPECT_FALSE(scenario::uses_catalog(s.guidance.trajectory_update));
  const scenario::Scenario d = scenario::parse_scenario("name: t\n", "t.yaml", ".");
  EXPECT_EQ(d.guidance.trajectory_update.predictor_corrector.step_s, 1.0);
  EXPECT_EQ(d.guidance.trajectory_update.predictor_corrector.altitude_weight, kDefaultAltitudeWeight);
  const scenario::Scenario o = scenario::parse_scenario(
      "guidance:\n  trajectory_update:\n    predictor_corrector: {altitude_weight: 2.5, ratio_height_m: 3000}\n", "t.yaml",
      ".");
  EXPECT_EQ(o.guidance.trajectory_update.predictor_corrector.altitude_weight, 2.5);
  EXPECT_EQ(o.guidance.trajectory_update.predictor_corrector.ratio_height_m, 3000.0);
  EXPECT_EQ(d.guidance.trajectory_update.predictor_corrector.ratio_height_m, kDefaultRatioHeight_m);
  scenario::Scenario m = s;
  m.guidance.trajectory_update.predictor_corrector = {0.5, 9, 0.02, 0.3, 0.7, 25000.0};
  EXPECT_EQ(scenario::parse_scenario(scenario::dump_scenario(m), "dump.yaml", "."), m);
  auto error_of = [](const std::string& text) -> std::string {
    try {
      scenario::parse_scenario(text, "t.yaml", ".");
    } catch (const scenario::ScenarioError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector: {step_s: 0}\n"),
            "t.yaml:3:35: guidance.trajectory_update.predictor_corrector.step_s: must be > 0 and <= 10, got 0");
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector:\n      max_iterations: 0\n"),
            "t.yaml:4:23: guidance.trajectory_update.predictor_corrector.max_iterations: must be an integer in [1, 100], got 0");
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector: {factor_gain: 0}\n"),
            "t.yaml:3:40: guidance.trajectory_update.predictor_corrector.factor_gain: must be > 0 and <= 1, got 0");
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector: {tolerance_km: -1}\n"),
            "t.yaml:3:41: guidance.trajectory_update.predictor_corrector.tolerance_km: must be > 0 and <= 10000, got -1");
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector: {altitude_weight: 0}\n"),
            "t.yaml:3:44: guidance.trajectory_update.predictor_corrector.altitude_weight: must be > 0 and <= 10, got 0");
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector:\n      altitude_weight: 11\n"),
            "t.yaml:4:24: guidance.trajectory_update.predictor_corrector.altitude_weight: must be > 0 and <= 10, got 11");
  EXPECT_EQ(error_of("guidance:\n  trajectory_update:\n    predictor_corrector: {ratio_height_m: -5}\n"),
            "t.yaml:3:43: guidance.trajectory_update.predictor_corrector.ratio_height_m: must be > 0 and <= 10000000, got -5");
}
