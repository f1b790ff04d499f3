// Closed loop: the tracker flies a perturbed vehicle (denser atmosphere, higher drag
// coefficient, shallower entry) along a reference flown at nominal conditions (constant
// 50-degree bank with reversals); fixed-step RK4 at 10 Hz, first-order bank lag of 1 s, perfect
// navigation. The drag error must stay small where an open-loop replay of the reference bank
// drifts, without chattering, and the vehicle must arrive near the reference's end point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closed_loop.hpp"

namespace gnc::guidance::testing {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTargetLon = 11.3 * kDeg, kTargetLat = 23.3 * kDeg;  // Table 6.1

struct Metrics {
  double max_rel_error_late = 0.0;  // max |D - D_ref(E)|/D_ref(E) from the drag peak to the end
  double rel_error_at_engage = 0.0;
  double crossrange_m = 0.0;        // from the entry-to-target great circle
  double miss_m = 0.0;              // distance to the reference's end point
  int reversals = 0;
  double saturated_fraction = 0.0;  // of the engaged steps
  double dive_s = 0.0;              // time at full lift-down with 1 <= D <= 40 m/s^2 before the peak
  double peak_overshoot = 0.0;      // max D / max D_ref - 1
};

Metrics metrics(const FlightResult& f, const msg::ReferenceTrajectory& ref) {
  Metrics m;
  size_t ipk = 0;
  for (size_t i = 0; i < ref.drag_mps2.size(); ++i)
    if (ref.drag_mps2[i] > ref.drag_mps2[ipk]) ipk = i;
  const ReferenceProfile prof(ref);
  bool first = true;
  int engaged = 0, saturated = 0;
  double peak = 0.0;
  for (size_t i = 0; i < f.samples.size(); ++i) {
    const Sample& s = f.samples[i];
    peak = std::fmax(peak, s.drag_mps2);
    if (i > 0 && s.engaged && s.saturation == -1 && s.drag_mps2 <= 40.0 && s.energy_jkg > ref.energy_jkg[ipk])
      m.dive_s += s.time_s - f.samples[i - 1].time_s;
    const double dref = prof.at(s.energy_jkg).drag_mps2;
    const double rel = (s.drag_mps2 - dref) / dref;
    if (first && s.drag_mps2 >= 10.0) {
      m.rel_error_at_engage = rel;
      first = false;
    }
    if (s.energy_jkg < ref.energy_jkg[ipk] && s.energy_jkg > ref.energy_jkg.back())
      m.max_rel_error_late = std::fmax(m.max_rel_error_late, std::fabs(rel));
    if (s.engaged) {
      ++engaged;
      if (s.saturation != 0) ++saturated;
    }
  }
  m.saturated_fraction = engaged ? static_cast<double>(saturated) / engaged : 0.0;
  m.peak_overshoot = peak / ref.drag_mps2[ipk] - 1.0;
  const Sample& e = f.samples.back();
  const double lon_t = ref.longitude_rad.back(), lat_t = ref.latitude_rad.back();
  m.crossrange_m = crossrange_m(0.0, 25.0 * kDeg, lon_t, lat_t, e.longitude_rad, e.latitude_rad);
  m.miss_m = distance_m(lon_t, lat_t, e.longitude_rad, e.latitude_rad);
  m.reversals = f.reversals;
  return m;
}

void print(const char* name, const Metrics& m) {
  std::printf("%-26s engage %+.4f late max %.4f crossrange %+6.0f m miss %6.0f m reversals %d saturated %.2f"
              " dive %.1f s peak %+.3f\n",
              name, m.rel_error_at_engage, m.max_rel_error_late, m.crossrange_m, m.miss_m,
              m.reversals, m.saturated_fraction, m.dive_s, m.peak_overshoot);
}

class ClosedLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const FlightResult f = fly_constant_bank(FlightSetup{}, 50.0 * kDeg, kTargetLon, kTargetLat);
    ref_ = new msg::ReferenceTrajectory(reference_from(f, 10, 1));
  }
  static void TearDownTestSuite() { delete ref_; }

  static DragTrackerConfig config() {
    DragTrackerConfig c;
    c.target_longitude_rad = ref_->longitude_rad.back();
    c.target_latitude_rad = ref_->latitude_rad.back();
    return c;
  }
  static Metrics tracked(const FlightSetup& s, const DragTrackerConfig& c, const char* name) {
    DragTracker tr(c, guidance_model());
    EXPECT_EQ(tr.set_reference(*ref_), ReferenceError::None);
    const Metrics m = metrics(fly_tracked(s, tr), *ref_);
    print(name, m);
    return m;
  }
  static Metrics open_loop(const FlightSetup& s, const char* name) {
    const Metrics m = metrics(fly_constant_bank(s, 50.0 * kDeg, ref_->longitude_rad.back(),
                                                ref_->latitude_rad.back()), *ref_);
    print(name, m);
    return m;
  }
  static msg::ReferenceTrajectory* ref_;
};
msg::ReferenceTrajectory* ClosedLoop::ref_ = nullptr;

TEST_F(ClosedLoop, NominalFollowsTheReferenceWithoutChattering) {
  const Metrics m = tracked(FlightSetup{}, config(), "nominal");
  EXPECT_LT(m.max_rel_error_late, 0.03);  // 0.006 with constant gains (no time-domain cap)
  EXPECT_LT(m.saturated_fraction, 0.05);
  EXPECT_LT(std::fabs(m.crossrange_m), 1000.0);
  EXPECT_LT(m.miss_m, 3000.0);
}

TEST_F(ClosedLoop, ExactAtmosphereCurvatureChatters) {
  // The decision of guidance_model.hpp: without the altitude window the linearising command
  // follows the spline ringing of (ln rho)'' and spends about a tenth of the time at a bank limit
  // (with the window: about 1 %).
  DragTrackerConfig c = config();
  c.altitude_window_m = 0.0;
  EXPECT_GT(tracked(FlightSetup{}, c, "nominal, window 0").saturated_fraction, 0.08);
}

TEST_F(ClosedLoop, HigherDragCoefficientIsTracked) {
  FlightSetup s;
  s.cd_scale = 1.05;
  s.ideal_factors = false;  // EKF factors at 1: the law sees the extra drag through the IMU
  const Metrics m = tracked(s, config(), "CD +5 %");
  const Metrics o = open_loop(s, "CD +5 %, open loop");
  EXPECT_GT(o.max_rel_error_late, 0.05);  // the perturbation matters
  // The time-domain frequency cap (0.1 rad/s) softens the loop after the peak: 4.9 % late
  // against 0.16 % with constant gains (docs/drag_tracking.md), still below open loop.
  EXPECT_LT(m.max_rel_error_late, 0.055);
  EXPECT_LT(m.max_rel_error_late, o.max_rel_error_late);
  EXPECT_LT(std::fabs(m.crossrange_m), 1000.0);
  EXPECT_LT(m.miss_m, 5000.0);
  EXPECT_LT(m.miss_m, o.miss_m);
  EXPECT_GE(m.reversals, 2);
}

TEST_F(ClosedLoop, DenserAtmosphereIsTracked) {
  FlightSetup s;
  s.density_scale = 1.1;
  s.ideal_factors = false;
  const Metrics m = tracked(s, config(), "density +10 %");
  EXPECT_LT(m.max_rel_error_late, 0.025);
  EXPECT_LT(std::fabs(m.crossrange_m), 1000.0);
  EXPECT_LT(m.miss_m, 5000.0);
}

TEST_F(ClosedLoop, ShallowerEntryErrorConverges) {
  FlightSetup s;
  s.entry_flight_path_offset_rad = 0.5 * kDeg;
  s.cd_scale = 1.05;
  s.ideal_factors = false;
  const Metrics o = open_loop(s, "gamma +0.5 deg, open loop");
  const Metrics m = tracked(s, config(), "gamma +0.5 deg, CD +5 %");
  EXPECT_LT(m.rel_error_at_engage, -0.04);  // a real initial error at engagement ...
  EXPECT_GT(o.max_rel_error_late, 0.05);
  EXPECT_LT(m.max_rel_error_late, 0.055);   // ... that the tracker reduces (capped gains)
  // The range flown before engagement (open loop on u_ref) is not recovered by drag tracking
  // (3.5 covers the tracked part only); the trajectory update handles it in the full system.
  EXPECT_LT(m.miss_m, 0.65 * o.miss_m);
}

// The dive of docs/two_dof.md: a shallower entry leaves the drag a few per cent below the
// reference in the low-drag phase. With gains constant in energy the K_D term (|D'|/D >> omega
// there) commands full lift-down for many seconds (27 s). The relative error alone removes
// little of it (19 s), the time-domain cap (default) little (23 s); the relative error with
// the feedback authority limit (options) removes it, at a cost in the campaign
// (docs/drag_tracking.md, "Measured").
TEST_F(ClosedLoop, FeedbackLimitPreventsTheDive) {
  FlightSetup s;
  s.entry_flight_path_offset_rad = 0.45 * kDeg;
  DragTrackerConfig constant = config();
  constant.max_time_frequency_rad_s = 1e3;  // never caps: the gains of Section 3.1.3
  DragTrackerConfig limited = constant;
  limited.relative_error = true;
  limited.feedback_limit = 1.0;
  const Metrics a = tracked(s, constant, "gamma +0.45, constant");
  const Metrics c = tracked(s, config(), "gamma +0.45, capped");
  const Metrics r = tracked(s, limited, "gamma +0.45, limited");
  EXPECT_LT(a.rel_error_at_engage, -0.02);  // the deficit is there
  EXPECT_GT(a.dive_s, 20.0);
  EXPECT_LT(c.dive_s, a.dive_s);
  EXPECT_LT(r.dive_s, 0.2 * a.dive_s);
}

TEST_F(ClosedLoop, ModelDragUsesTheEkfFactors) {
  // With the model drag in the law, the EKF factors carry the perturbation: converged factors
  // track, factors left at 1 do not.
  FlightSetup s;
  s.density_scale = 1.1;
  DragTrackerConfig c = config();
  c.law_uses_sensed_drag = false;
  s.ideal_factors = true;
  EXPECT_LT(tracked(s, c, "model drag, EKF converged").max_rel_error_late, 0.025);
  s.ideal_factors = false;
  EXPECT_GT(tracked(s, c, "model drag, factors at 1").max_rel_error_late, 0.05);
}

TEST_F(ClosedLoop, NavigationNoiseIsTolerated) {
  // White noise on the estimate (10x the EKF's assumed accelerometer sigma on the drag).
  FlightSetup s;
  s.cd_scale = 1.05;
  s.ideal_factors = false;
  s.drag_noise_mps2 = 0.1;
  s.altitude_noise_m = 20.0;
  s.velocity_noise_mps = 0.2;
  s.flight_path_noise_rad = 0.1 * kDeg;
  s.seed = 42;
  const Metrics m = tracked(s, config(), "CD +5 %, navigation noise");
  EXPECT_LT(m.max_rel_error_late, 0.055);
  EXPECT_LT(m.saturated_fraction, 0.3);
  EXPECT_LT(std::fabs(m.crossrange_m), 1000.0);
  EXPECT_LT(m.miss_m, 5000.0);
}

}  // namespace
}  // namespace gnc::guidance::testing
