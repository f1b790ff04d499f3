#include "gnc/nodes/reference_design.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/guidance/reference_profile.hpp"
#include "gnc/msg/reference_sample.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/load.hpp"

using namespace gnc;

namespace {
scenario::Scenario nominal() { return scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml"); }
}  // namespace

// The design's own flight reaches the stop energy at the target: downrange and altitude
// residuals are what Levenberg-Marquardt drove to zero; a re-flight with the reported bank
// profile reproduces them (independent evaluation of the returned parameters).
TEST(ReferenceDesign, NominalHitsTargetAtStopEnergy) {
  const scenario::Scenario s = nominal();
  const guidance::DragTrackerConfig c = nodes::make_tracker_config(s);
  const nodes::ReferenceDesign d = nodes::design_fixed_reference(s, c);
  std::printf("design: bank %.2f -> %.2f deg, %d iterations, %d flights, miss dr %.3f km cr %.3f km h %.3f km, v %.1f m/s, %zu samples\n",
              d.bank_start_deg, d.bank_end_deg, d.iterations, d.flights, d.miss.downrange_km, d.miss.crossrange_km,
              d.miss.altitude_km, d.terminal_velocity_mps, d.reference.energy_jkg.size());
  ASSERT_TRUE(d.reference.valid) << d.reference.reason;
  EXPECT_EQ(guidance::check_reference(d.reference), guidance::ReferenceError::None);
  EXPECT_LT(std::fabs(d.miss.downrange_km), 0.05);
  const trajectory_update::DesignFlight f = nodes::fly_design(s, nodes::make_guidance_model(s), c, d.bank_start_deg * M_PI / 180, d.bank_end_deg * M_PI / 180, false);
  EXPECT_NEAR(f.miss.downrange_km, d.miss.downrange_km, 1e-6);
  EXPECT_LT(std::fabs(f.miss.crossrange_km), 2.0);
}

// The tracker's profile built from the designed reference reproduces its samples.
TEST(ReferenceDesign, ProfileInterpolatesTheSamples) {
  const scenario::Scenario s = nominal();
  const nodes::ReferenceDesign d = nodes::design_fixed_reference(s, nodes::make_tracker_config(s));
  const guidance::ReferenceProfile p(d.reference);
  for (std::size_t i = 0; i < d.reference.energy_jkg.size(); i += 10)
    EXPECT_NEAR(p.at(d.reference.energy_jkg[i]).drag_mps2, d.reference.drag_mps2[i], 1e-9 + 1e-9 * d.reference.drag_mps2[i]);
}

#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"

// The drag tracker accepts the designed reference and, on the reference's own state, reports
// the reference drag and (nearly) no drag error.
TEST(ReferenceDesign, TrackerOnReferenceStateSeesNoError) {
  const scenario::Scenario s = nominal();
  const nodes::ReferenceDesign d = nodes::design_fixed_reference(s, nodes::make_tracker_config(s));
  guidance::DragTracker tracker(nodes::make_tracker_config(s), nodes::make_guidance_model(s));
  ASSERT_EQ(tracker.set_reference(d.reference), guidance::ReferenceError::None);
  const std::size_t i = d.reference.energy_jkg.size() / 2;
  msg::NavEstimate n = msg::estimate_at(d.reference, i);
  n.drag_mps2 = d.reference.drag_mps2[i];
  const msg::BankCommand c = tracker.step(n);
  EXPECT_NEAR(c.drag_ref_mps2, d.reference.drag_mps2[i], 1e-9);
  EXPECT_NEAR(c.drag_error_mps2, 0.0, 1e-9);
}
