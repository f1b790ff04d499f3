// DragTracker: reference handling (validation, integral reset / keep), engagement, the blend
// (6.36), the command at a trajectory switch, the EKF factors, the command message, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include "closed_loop.hpp"

// Counts heap allocations of the whole test program (replaceable global operator new).
namespace {
std::size_t g_allocations = 0;
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace gnc::guidance::testing {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class Tracker : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    flight_ = new FlightResult(fly_constant_bank(FlightSetup{}, 50.0 * kDeg, 11.3 * kDeg, 23.3 * kDeg));
    ref_ = new msg::ReferenceTrajectory(reference_from(*flight_, 10, 1));
  }
  static void TearDownTestSuite() {
    delete ref_;
    delete flight_;
  }
  // Navigation estimate at sample i of the reference flight with the sensed drag offset by dD.
  static msg::NavEstimate nav_at(size_t i, double dD = 0.0) {
    const Sample& s = flight_->samples[i];
    msg::NavEstimate n;
    n.tick = static_cast<uint32_t>(i);
    n.time_s = s.time_s;
    n.altitude_m = s.altitude_m;
    n.longitude_rad = s.longitude_rad;
    n.latitude_rad = s.latitude_rad;
    n.velocity_mps = s.velocity_mps;
    n.flight_path_rad = s.flight_path_rad;
    n.heading_rad = s.heading_rad;
    n.energy_jkg = s.energy_jkg;
    n.drag_mps2 = s.drag_mps2 + dD;
    return n;
  }
  static size_t first_with_drag(double d) {
    size_t i = 0;
    while (flight_->samples[i].drag_mps2 < d) ++i;
    return i;
  }
  static FlightResult* flight_;
  static msg::ReferenceTrajectory* ref_;
};
FlightResult* Tracker::flight_ = nullptr;
msg::ReferenceTrajectory* Tracker::ref_ = nullptr;

TEST_F(Tracker, NewReferenceResetsTheIntegralUnlessKept) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const size_t i0 = first_with_drag(20.0);
  // J = integral of the feedback's error (dz = ln(D/D_ref) by default) over energy
  // (trapezoidal, dE < 0 along the flight) of the reported errors.
  double expect = 0.0, e_prev = 0.0, d_prev = 0.0;
  for (size_t i = i0; i < i0 + 20; ++i) {  // about +0.02 m/s^2 error, inside the bank limits
    tr.step(nav_at(i, 0.02));
    ASSERT_EQ(tr.last().bank.saturation, 0);
    const double e = tr.last().energy_jkg, d = tr.last().error;
    if (i > i0) expect += 0.5 * (d + d_prev) * (e - e_prev);
    e_prev = e;
    d_prev = d;
  }
  const double j = tr.drag_error_integral();
  EXPECT_NEAR(j, expect, 1e-6 * std::fabs(expect));
  EXPECT_LT(j, 0.0);

  msg::ReferenceTrajectory next = *ref_;
  next.seq = 2;
  ASSERT_EQ(tr.set_reference(next, /*keep_integral=*/true), ReferenceError::None);
  EXPECT_EQ(tr.drag_error_integral(), j);
  EXPECT_EQ(tr.reference_seq(), 2u);
  next.seq = 3;
  ASSERT_EQ(tr.set_reference(next), ReferenceError::None);
  EXPECT_EQ(tr.drag_error_integral(), 0.0);
  // The first step after the reset starts a new integral (no trapezoid across the reset).
  tr.step(nav_at(i0 + 20, 0.02));
  EXPECT_EQ(tr.drag_error_integral(), 0.0);
  tr.step(nav_at(i0 + 21, 0.02));
  EXPECT_LT(tr.drag_error_integral(), 0.0);
}

TEST_F(Tracker, RejectsInvalidReferencesAndKeepsTheCurrentOne) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const size_t i0 = first_with_drag(20.0);
  tr.step(nav_at(i0, 0.02));
  tr.step(nav_at(i0 + 1, 0.02));
  const double j = tr.drag_error_integral();
  ASSERT_NE(j, 0.0);
  msg::ReferenceTrajectory bad = *ref_;
  bad.seq = 9;
  bad.valid = false;
  EXPECT_EQ(tr.set_reference(bad), ReferenceError::NotValid);
  bad.valid = true;
  bad.flight_path_rad.pop_back();
  EXPECT_EQ(tr.set_reference(bad), ReferenceError::StateSizeMismatch);
  EXPECT_EQ(tr.reference_seq(), 1u);
  EXPECT_EQ(tr.drag_error_integral(), j);
  EXPECT_EQ(tr.step(nav_at(i0 + 2)).ref_seq, 1u);
}

TEST_F(Tracker, WithoutReferenceCommandsLiftNeutral) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  const msg::BankCommand c = tr.step(nav_at(first_with_drag(30.0)));
  EXPECT_NEAR(std::fabs(c.bank_cmd_rad), 90.0 * kDeg, 1e-12);
  EXPECT_EQ(c.ref_seq, 0u);
  EXPECT_FALSE(tr.last().engaged);
}

TEST_F(Tracker, SaturationFreezesTheIntegral) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const size_t i0 = first_with_drag(20.0);
  for (size_t i = i0; i < i0 + 5; ++i) tr.step(nav_at(i, 3.0));  // far too much drag
  EXPECT_EQ(tr.last().bank.saturation, 1);
  EXPECT_EQ(tr.drag_error_integral(), 0.0);
}

// The feedback authority: |o| <= feedback_limit (L/D)_m, so that at low drag (s = 0) the command
// stays within that distance of u_ref whatever the error; the integral is frozen while o is
// limited and runs again once it is not.
TEST_F(Tracker, FeedbackLimitKeepsTheReferenceAndFreezesTheIntegral) {
  DragTrackerConfig c;
  c.feedback_limit = 0.25;
  c.blend.start_fraction = 0.5;  // s = 0 up to 25 % of the peak drag
  DragTracker tr(c, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const size_t i0 = first_with_drag(8.0);
  for (size_t i = i0; i < i0 + 20; ++i) {
    tr.step(nav_at(i, -0.1 * flight_->samples[i].drag_mps2));  // 10 % less drag
    const TrackingTerms& t = tr.last();
    ASSERT_TRUE(t.engaged);
    ASSERT_EQ(t.blend_gain, 0.0);
    EXPECT_TRUE(t.feedback_limited);
    EXPECT_EQ(std::fabs(t.lod_feedback), 0.25 * t.lod_model);  // at the limit
    EXPECT_EQ(t.lod_cmd, t.lod_feedforward + t.lod_feedback);
    EXPECT_EQ(t.bank.saturation, 0);  // u_ref is not overridden
    EXPECT_EQ(tr.drag_error_integral(), 0.0);
  }
  // Unlimited (a small error): the integral runs from the next step on.
  for (size_t i = i0 + 20; i < i0 + 23; ++i) tr.step(nav_at(i, -0.001 * flight_->samples[i].drag_mps2));
  EXPECT_FALSE(tr.last().feedback_limited);
  EXPECT_GT(tr.drag_error_integral(), 0.0);  // J = integral of dz dE with dz < 0 and dE < 0
}

// Time-domain frequency cap: where omega v D exceeds the cap, the step's energy-domain omega is
// cap / (v D) (3.40a with |E-dot| = v D, 2.21) and the gains are those of tracking_gains at it;
// below, the configured omega.
TEST_F(Tracker, TimeFrequencyCapLowersTheEnergyGains) {
  DragTrackerConfig c;
  c.max_time_frequency_rad_s = 0.1;
  DragTracker tr(c, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const msg::NavEstimate low = nav_at(first_with_drag(3.0));
  ASSERT_LT(c.omega_per_jkg * low.velocity_mps * low.drag_mps2, 0.1);
  tr.step(low);
  EXPECT_EQ(tr.last().omega_per_jkg, c.omega_per_jkg);
  EXPECT_EQ(tr.gains().kd, tracking_gains(c.omega_per_jkg, c.damping, c.integral_pole_ratio).kd);
  const msg::NavEstimate high = nav_at(first_with_drag(50.0));
  tr.step(high);
  const double w = tr.last().omega_per_jkg;
  EXPECT_LT(w, 0.5 * c.omega_per_jkg);
  EXPECT_NEAR(w * high.velocity_mps * high.drag_mps2, 0.1, 1e-15);
  const TrackingGains g = tracking_gains(w, c.damping, c.integral_pole_ratio);
  EXPECT_EQ(tr.gains().kp, g.kp);
  EXPECT_EQ(tr.gains().kd, g.kd);
  EXPECT_EQ(tr.gains().ki, g.ki);
}

TEST_F(Tracker, BelowTheEngageDragFollowsTheFeedforward) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const size_t i = first_with_drag(0.3);
  tr.step(nav_at(i, 0.2));  // below the default engage level of 1 m/s^2
  EXPECT_FALSE(tr.last().engaged);
  EXPECT_EQ(tr.last().lod_cmd, tr.last().ref.lod_vertical);
  EXPECT_EQ(tr.drag_error_integral(), 0.0);
  tr.step(nav_at(first_with_drag(2.0)));
  EXPECT_TRUE(tr.last().engaged);
}

// (6.36): u = u_ref + s (l - u_ref) + o, with s from the reference's peak drag.
TEST_F(Tracker, BlendFollowsSixThirtySix) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  double peak = 0.0;
  for (double d : ref_->drag_mps2) peak = std::fmax(peak, d);
  EXPECT_DOUBLE_EQ(tr.blend_range().full_mps2, 0.5 * peak);
  for (double d : {3.0, 0.25 * peak, 0.45 * peak}) {
    tr.step(nav_at(first_with_drag(d), 0.3));
    const TrackingTerms& t = tr.last();
    ASSERT_TRUE(t.engaged);
    EXPECT_EQ(t.blend_gain, blend_gain(tr.blend_range(), t.drag_sensed_mps2));
    EXPECT_GT(t.blend_gain, 0.0);
    EXPECT_LT(t.blend_gain, 1.0);
    const double u = t.lod_feedforward + t.blend_gain * (t.lod_linearising - t.lod_feedforward) + t.lod_feedback;
    EXPECT_NEAR(t.lod_cmd, u, 1e-15 * (1.0 + std::fabs(t.lod_linearising)));
    EXPECT_NE(t.lod_feedback, 0.0);  // o acts in the low-drag phase too
  }
}

TEST_F(Tracker, BlendLimits) {
  // s -> 0 (drag below D_0): the command is u_ref + o, the linearising part drops out entirely.
  DragTrackerConfig c;
  c.blend.start_fraction = 0.5;  // D_0 = 25 % of the peak
  DragTracker low(c, guidance_model());
  ASSERT_EQ(low.set_reference(*ref_), ReferenceError::None);
  low.step(nav_at(first_with_drag(5.0), 0.3));
  ASSERT_TRUE(low.last().engaged);
  EXPECT_EQ(low.last().blend_gain, 0.0);
  EXPECT_EQ(low.last().lod_cmd, low.last().lod_feedforward + low.last().lod_feedback);
  // s -> 1 (drag above D_1, after the peak): the plain feedback linearisation l + o (3.34).
  DragTracker high(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(high.set_reference(*ref_), ReferenceError::None);
  size_t ipk = 0;
  for (size_t i = 0; i < flight_->samples.size(); ++i)
    if (flight_->samples[i].drag_mps2 > flight_->samples[ipk].drag_mps2) ipk = i;
  high.step(nav_at(ipk + 50, 0.3));
  const TrackingTerms& t = high.last();
  EXPECT_EQ(t.blend_gain, 1.0);
  EXPECT_NEAR(t.lod_cmd, t.lod_linearising + t.lod_feedback, 1e-15);
}

// At a trajectory switch the law is continuous except for what the mode prescribes: republishing
// the same trajectory leaves the command unchanged when the integral is kept (asynchronous mode),
// and changes it by exactly the removed integral term K_I J / b when it is reset (synchronous).
TEST_F(Tracker, CommandAtATrajectorySwitch) {
  DragTracker kept(DragTrackerConfig{}, guidance_model()), reset(DragTrackerConfig{}, guidance_model()),
      none(DragTrackerConfig{}, guidance_model());
  for (DragTracker* tr : {&kept, &reset, &none}) ASSERT_EQ(tr->set_reference(*ref_), ReferenceError::None);
  const size_t i0 = first_with_drag(30.0);
  for (size_t i = i0; i < i0 + 30; ++i)
    for (DragTracker* tr : {&kept, &reset, &none}) tr->step(nav_at(i, 0.05));
  const double j = none.drag_error_integral();
  ASSERT_NE(j, 0.0);
  msg::ReferenceTrajectory same = *ref_;
  same.seq = 2;
  ASSERT_EQ(kept.set_reference(same, /*keep_integral=*/true), ReferenceError::None);
  ASSERT_EQ(reset.set_reference(same), ReferenceError::None);
  const msg::NavEstimate n = nav_at(i0 + 30, 0.05);
  const msg::BankCommand c_none = none.step(n);
  const msg::BankCommand c_kept = kept.step(n);
  reset.step(n);
  EXPECT_EQ(c_kept.bank_cmd_rad, c_none.bank_cmd_rad);
  EXPECT_EQ(kept.last().lod_cmd, none.last().lod_cmd);
  EXPECT_EQ(reset.drag_error_integral(), 0.0);
  // o = nu / b (absolute form, default); D nu_z / b in the relative form (D: the sensed drag).
  const double b = none.last().law.b, ki = none.gains().ki;
  const double d = none.config().relative_error ? none.last().drag_sensed_mps2 : 1.0;
  // none integrated one more trapezoid than it had at the switch; reset restarted from zero.
  const double jump = reset.last().lod_cmd - none.last().lod_cmd;
  EXPECT_NEAR(jump, d * ki * none.drag_error_integral() / b, 1e-12);
  EXPECT_NE(jump, 0.0);
}

TEST_F(Tracker, EkfFactorsScaleTheModelLiftOverDrag) {
  DragTracker a(DragTrackerConfig{}, guidance_model()), b(DragTrackerConfig{}, guidance_model());
  a.set_reference(*ref_);
  b.set_reference(*ref_);
  msg::NavEstimate n = nav_at(first_with_drag(40.0));
  a.step(n);
  n.lift_factor = 0.9;
  n.drag_factor = 1.1;
  n.mass_factor = 1.05;
  b.step(n);
  EXPECT_NEAR(b.last().lod_model, a.last().lod_model * 0.9 / 1.1, 1e-15);
  EXPECT_NEAR(b.last().drag_model_mps2, a.last().drag_model_mps2 * 1.1 / 1.05, 1e-12);
  // Same commanded vertical L/D, less lift authority: the bank magnitude is smaller.
  EXPECT_EQ(b.last().lod_cmd, a.last().lod_cmd);
  EXPECT_NEAR(std::cos(b.last().bank.bank_rad) * b.last().lod_model, b.last().lod_cmd, 1e-12);
  EXPECT_LT(b.last().bank.bank_rad, a.last().bank.bank_rad);
}

TEST_F(Tracker, OnTheReferenceTheCommandIsTheReferenceControl) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  ASSERT_EQ(tr.reference().derivative_source(), DerivativeSource::Model);
  // At a reference sample with zero error the linearising part equals u_ref (6.35) and the
  // feedback part vanishes.
  for (size_t k = 80; k < ref_->energy_jkg.size(); k += 25) {
    const size_t i = 10 * k;
    const msg::BankCommand c = tr.step(nav_at(i));
    const TrackingTerms& t = tr.last();
    EXPECT_NEAR(t.lod_linearising, ref_->lod_vertical[k], 1e-9) << "sample " << k;
    EXPECT_NEAR(t.drag_error, 0.0, 1e-12);
    EXPECT_NEAR(t.drag_error_d1, 0.0, 1e-15);
    EXPECT_EQ(c.drag_ref_mps2, t.ref.drag_mps2);
    EXPECT_EQ(c.lod_cmd, t.bank.lod_vertical);
    EXPECT_EQ(c.tick, static_cast<uint32_t>(i));
    EXPECT_NEAR(std::fabs(c.bank_cmd_rad), t.bank.bank_rad, 0.0);
  }
}

TEST_F(Tracker, HigherDragThanReferenceCommandsMoreLift) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
  const size_t i = first_with_drag(40.0);
  tr.step(nav_at(i, 2.0));
  EXPECT_GT(tr.last().lod_feedback, 0.0);  // too much drag: climb (more lift up)
  DragTracker tr2(DragTrackerConfig{}, guidance_model());
  tr2.set_reference(*ref_);
  tr2.step(nav_at(i, -2.0));
  EXPECT_LT(tr2.last().lod_feedback, 0.0);
}

TEST_F(Tracker, IsDeterministic) {
  DragTracker a(DragTrackerConfig{}, guidance_model()), b(DragTrackerConfig{}, guidance_model());
  a.set_reference(*ref_);
  b.set_reference(*ref_);
  for (size_t i = 0; i < flight_->samples.size(); i += 7) {
    const msg::BankCommand ca = a.step(nav_at(i, 0.3));
    const msg::BankCommand cb = b.step(nav_at(i, 0.3));
    ASSERT_EQ(std::memcmp(&ca.bank_cmd_rad, &cb.bank_cmd_rad, sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(&ca.lod_cmd, &cb.lod_cmd, sizeof(double)), 0);
  }
}

TEST_F(Tracker, StepDoesNotAllocate) {
  DragTracker tr(DragTrackerConfig{}, guidance_model());
  const std::size_t at_start = g_allocations;
  tr.set_reference(*ref_);
  EXPECT_GT(g_allocations, at_start);  // the counter sees the splines being built
  std::vector<msg::NavEstimate> navs;
  for (size_t i = 0; i < flight_->samples.size(); i += 3) navs.push_back(nav_at(i, 0.1));
  const std::size_t before = g_allocations;
  double sum = 0.0;
  for (const msg::NavEstimate& n : navs) sum += tr.step(n).bank_cmd_rad;
  EXPECT_EQ(g_allocations, before);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(TrackerConfig, DefaultsAreValidAndBadFieldsAreNamed) {
  EXPECT_STREQ(check_config(DragTrackerConfig{}), "");
  DragTrackerConfig c;
  c.bank_min_rad = 2.0;
  c.bank_max_rad = 1.0;
  EXPECT_NE(std::strstr(check_config(c), "bank_min_rad"), nullptr);
  c = DragTrackerConfig{};
  c.deadband.velocity_low_mps = 6000.0;
  EXPECT_NE(std::strstr(check_config(c), "deadband.velocity_low_mps"), nullptr);
  c = DragTrackerConfig{};
  c.omega_per_jkg = 0.0;
  EXPECT_NE(std::strstr(check_config(c), "omega_per_jkg"), nullptr);
  c = DragTrackerConfig{};
  c.feedback_limit = 0.0;
  EXPECT_NE(std::strstr(check_config(c), "feedback_limit"), nullptr);
  c = DragTrackerConfig{};
  c.max_time_frequency_rad_s = -1.0;
  EXPECT_NE(std::strstr(check_config(c), "max_time_frequency_rad_s"), nullptr);
}

}  // namespace
}  // namespace gnc::guidance::testing
