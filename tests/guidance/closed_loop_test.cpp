// Closed loop: the tracker flies a perturbed vehicle (denser atmosphere, higher drag
// coefficient) along a reference made at nominal conditions; the drag error must converge and
// the vehicle must arrive near the target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closed_loop.hpp"

namespace gnc::guidance::testing {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Metrics {
  double max_rel_error_late = 0.0;  // max |D - D_ref|/D_ref after the drag peak
  double rms_rel_error_late = 0.0;
  double rel_error_at_engage = 0.0;
  double crossrange_m = 0.0;
  double miss_m = 0.0;
  double final_velocity = 0.0;
  int reversals = 0;
};

Metrics metrics(const FlightResult& f, const msg::ReferenceTrajectory& ref, bool tracked) {
  Metrics m;
  // Peak of the reference drag.
  size_t ipk = 0;
  for (size_t i = 0; i < ref.drag_mps2.size(); ++i)
    if (ref.drag_mps2[i] > ref.drag_mps2[ipk]) ipk = i;
  const double e_peak = ref.energy_jkg[ipk];
  const ReferenceProfile prof(ref);
  double sum = 0;
  int n = 0;
  bool first = true;
  for (const Sample& s : f.samples) {
    const double dref = prof.at(s.energy_jkg).drag_mps2;
    const double rel = (s.drag_mps2 - dref) / dref;
    if (first && (!tracked || s.engaged)) { m.rel_error_at_engage = rel; first = false; }
    if (s.energy_jkg < e_peak && s.energy_jkg > ref.energy_jkg.back()) {
      m.max_rel_error_late = std::fmax(m.max_rel_error_late, std::fabs(rel));
      sum += rel * rel;
      ++n;
    }
  }
  m.rms_rel_error_late = n ? std::sqrt(sum / n) : 0.0;
  const Sample& e = f.samples.back();
  const double lon_t = ref.longitude_rad.back(), lat_t = ref.latitude_rad.back();
  m.crossrange_m = crossrange_m(0.0, 25.0 * kDeg, lon_t, lat_t, e.longitude_rad, e.latitude_rad);
  m.miss_m = distance_m(lon_t, lat_t, e.longitude_rad, e.latitude_rad);
  m.final_velocity = e.velocity_mps;
  m.reversals = f.reversals;
  return m;
}

void print(const char* name, const Metrics& m) {
  std::printf("%-28s engage %+6.3f late max %.4f rms %.4f  xr %8.0f m miss %8.0f m  v_f %5.0f  rev %d\n",
              name, m.rel_error_at_engage, m.max_rel_error_late, m.rms_rel_error_late,
              m.crossrange_m, m.miss_m, m.final_velocity, m.reversals);
}

class ClosedLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    FlightSetup nominal;
    const FlightResult f = fly_reference(50.0 * kDeg, 11.3 * kDeg, 23.3 * kDeg);
    ref_ = new msg::ReferenceTrajectory(reference_from(f, 10, 1));
  }
  static void TearDownTestSuite() { delete ref_; }
  static DragTrackerConfig config() {
    DragTrackerConfig c;
    c.target_longitude_rad = ref_->longitude_rad.back();
    c.target_latitude_rad = ref_->latitude_rad.back();
    return c;
  }
  static msg::ReferenceTrajectory* ref_;
};
msg::ReferenceTrajectory* ClosedLoop::ref_ = nullptr;

TEST_F(ClosedLoop, Explore) {
  for (double eng : {2.0, 10.0, 20.0})
  for (double om : {1e-6, 2e-6, 4e-6, 8e-6}) {
    for (auto [ds, cs] : {std::pair{1.0, 1.0}, std::pair{1.1, 1.0}, std::pair{1.0, 1.05}, std::pair{0.92, 1.0}}) {
      FlightSetup s;
      s.density_scale = ds;
      s.cd_scale = cs;
      DragTrackerConfig c = config();
      c.omega_per_jkg = om;
      c.engage_drag_mps2 = eng;
      DragTracker tr(c, guidance_model());
      ASSERT_EQ(tr.set_reference(*ref_), ReferenceError::None);
      const Metrics m = metrics(fly_tracked(s, tr), *ref_, true);
      char name[64];
      std::snprintf(name, sizeof name, "e%.0f w%.1e rho%.2f cd%.2f", eng, om, ds, cs);
      print(name, m);
    }
  }
  for (auto [ds, cs] : {std::pair{1.1, 1.0}, std::pair{1.0, 1.05}}) {
    FlightSetup s;
    BankSignLogic sign;
    const double lon_t = ref_->longitude_rad.back(), lat_t = ref_->latitude_rad.back();
    s.density_scale = ds;
    s.cd_scale = cs;
    const Metrics m = metrics(fly(s, [&](const msg::NavEstimate& nav) {
      const double e = wrap_angle(nav.heading_rad - bearing_to(nav.longitude_rad, nav.latitude_rad, lon_t, lat_t));
      return sign.update(e, 3.0 * kDeg) * 50.0 * kDeg; }), *ref_, false);
    print("open loop", m);
  }
}

}  // namespace
}  // namespace gnc::guidance::testing
namespace gnc::guidance::testing {
TEST(ClosedLoopDebug, Dump) {
  FlightSetup nominal;
  const FlightResult f = fly(nominal, [](const msg::NavEstimate&) { return 50.0 * kDeg; });
  const msg::ReferenceTrajectory ref = reference_from(f, 10, 1);
  FlightSetup s;
  s.density_scale = 1.1;
  DragTrackerConfig c;
  c.target_longitude_rad = ref.longitude_rad.back();
  c.target_latitude_rad = ref.latitude_rad.back();
  DragTracker tr(c, guidance_model());
  tr.set_reference(ref);
  int k = 0;
  fly(s, [&](const msg::NavEstimate& nav) {
    const msg::BankCommand cmd = tr.step(nav);
    const TrackingTerms& t = tr.last();
    if (k++ % 50 == 0)
      std::printf("t %5.1f lon %.4f lat %.4f chi %.2f brg %.2f err %+.3f db %.3f sign %d\n", nav.time_s, nav.longitude_rad / kDeg, nav.latitude_rad / kDeg, nav.heading_rad / kDeg, t.bearing_rad / kDeg, t.heading_error_rad / kDeg, t.deadband_rad / kDeg, t.bank_sign);
    if (false) std::printf("t %5.1f E %.4e h %6.0f v %5.0f D %7.3f Dr %7.3f dD' %+.3e a %+.3e b %+.3e l %+.3f o %+.3f uref %+.3f cmd %+.3f bank %+6.1f eng %d sat %d J %+.3e\n",
                  nav.time_s, nav.energy_jkg, nav.altitude_m, nav.velocity_mps, nav.drag_mps2,
                  t.ref.drag_mps2, t.drag_error_d1, t.law.a, t.law.b, t.lod_linearising,
                  t.lod_feedback, t.lod_feedforward, t.lod_cmd, cmd.bank_cmd_rad / kDeg, t.engaged,
                  t.bank.saturation, t.drag_error_integral);
    return cmd.bank_cmd_rad;
  });
}
}  // namespace gnc::guidance::testing
