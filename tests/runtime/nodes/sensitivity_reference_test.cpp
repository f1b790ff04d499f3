// SensitivityReference on a real (small) entry catalog, prepared once for the suite by
// Algorithm 2 (entry_ocp::prepare: 6 references, 41 points, 10 arcs, no refinement, about 10 s):
// the catalog's nominal as a tracker reference, Theta at the nominal entry state gives the
// nominal back, a small entry error gives a valid adapted trajectory to the same target, a
// state far outside the correction space is rejected with its reason and no samples, and a
// catalog of another scenario is refused.
#include "gnc/nodes/sensitivity_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/guidance/reference_profile.hpp"
#include "gnc/models/constants.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/trajectory_update/update_verdict.hpp"
#include "gnc/scenario/load.hpp"

namespace gnc::nodes {
namespace {

constexpr double kDeg = models::kDegToRad;

class SensitivityReferenceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new scenario::Scenario(scenario::parse_scenario("guidance: {trajectory_update: {mode: sensitivity}}\n", "t.yaml", "."));
    entry_ocp::PrepareOptions o;
    o.references = 6;
    o.grid.points = 41;
    o.grid.arcs = 10;
    o.refine_passes = 0;
    catalog_ = std::make_shared<const feedback_law::Catalog>(
        entry_ocp::prepare(make_entry_problem(*scenario_), nominal_entry_parameters(*scenario_), o, nullptr).catalog);
  }
  static void TearDownTestSuite() {
    catalog_.reset();
    delete scenario_;
  }
  static msg::NavEstimate entry_nav() {  // the unperturbed entry interface, factors at 1
    const scenario::Entry& e = scenario_->entry;
    msg::NavEstimate n;
    n.altitude_m = e.altitude_m;
    n.longitude_rad = e.longitude_deg * kDeg;
    n.latitude_rad = e.latitude_deg * kDeg;
    n.velocity_mps = e.velocity_mps;
    n.flight_path_rad = e.flight_path_deg * kDeg;
    n.heading_rad = e.heading_deg * kDeg;
    return n;
  }
  static scenario::Scenario* scenario_;
  static std::shared_ptr<const feedback_law::Catalog> catalog_;
};
scenario::Scenario* SensitivityReferenceTest::scenario_ = nullptr;
std::shared_ptr<const feedback_law::Catalog> SensitivityReferenceTest::catalog_;

TEST_F(SensitivityReferenceTest, NominalIsATrackerReferenceEndingAtTheTarget) {
  const SensitivityReference g(*scenario_, catalog_);
  const msg::ReferenceTrajectory r = g.nominal();
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.source, msg::ReferenceSource::Sensitivity);
  EXPECT_EQ(guidance::check_reference(r), guidance::ReferenceError::None);
  ASSERT_EQ(r.energy_jkg.size(), 41u);
  EXPECT_NEAR(r.altitude_m.front(), 120000.0, 1e-3);
  EXPECT_EQ(r.time_s.front(), 0.0);
  EXPECT_NEAR(r.altitude_m.back(), scenario_->target.altitude_m, 1.0);  // (6.16d)
  EXPECT_NEAR(r.longitude_rad.back(), scenario_->target.longitude_deg * kDeg, 1e-6);
  EXPECT_NEAR(r.latitude_rad.back(), scenario_->target.latitude_deg * kDeg, 1e-6);
}

TEST_F(SensitivityReferenceTest, ThetaAtTheNominalEntryGivesTheNominal) {
  SensitivityReference g(*scenario_, catalog_);
  const msg::ReferenceTrajectory nom = g.nominal();
  const msg::ReferenceTrajectory r = g.update(entry_nav());
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.reason, "converged (tau 0.0000)");  // the verdict text of the nearest reference, tau 0
  ASSERT_EQ(r.drag_mps2.size(), nom.drag_mps2.size());
  for (size_t i = 0; i < r.drag_mps2.size(); ++i) {
    EXPECT_NEAR(r.drag_mps2[i], nom.drag_mps2[i], 1e-6 * (1.0 + nom.drag_mps2[i])) << i;
    EXPECT_NEAR(r.lod_vertical[i], nom.lod_vertical[i], 1e-6) << i;
  }
  ASSERT_NE(g.last(), nullptr);
  EXPECT_TRUE(g.last()->valid);
}

TEST_F(SensitivityReferenceTest, SmallEntryErrorIsCorrectedToTheSameTarget) {
  SensitivityReference g(*scenario_, catalog_);
  msg::NavEstimate n = entry_nav();
  n.time_s = 3.0;
  n.flight_path_rad += 0.02 * kDeg;
  n.drag_factor = 1.01;
  const msg::ReferenceTrajectory r = g.update(n);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.time_s.front(), 3.0);  // times from the estimate on
  EXPECT_NEAR(r.flight_path_rad.front(), n.flight_path_rad, 1e-6);
  EXPECT_NEAR(r.altitude_m.back(), scenario_->target.altitude_m, 1.0);
  EXPECT_NEAR(r.longitude_rad.back(), scenario_->target.longitude_deg * kDeg, 1e-6);
  const msg::ReferenceTrajectory nom = g.nominal();
  double diff = 0.0;
  for (size_t i = 0; i < r.drag_mps2.size(); ++i) diff = std::fmax(diff, std::fabs(r.drag_mps2[i] - nom.drag_mps2[i]));
  EXPECT_GT(diff, 1e-3);  // an adapted trajectory, not the nominal
}

TEST_F(SensitivityReferenceTest, StateOutsideTheCorrectionSpaceIsRejected) {
  SensitivityReference g(*scenario_, catalog_);
  msg::NavEstimate n = entry_nav();
  n.velocity_mps -= 1500.0;
  n.flight_path_rad -= 5.0 * kDeg;
  const msg::ReferenceTrajectory r = g.update(n);
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_NE(trajectory_update::parse_verdict(r.reason).outcome, "converged");
  EXPECT_GE(trajectory_update::parse_verdict(r.reason).tau, 0.0);
  EXPECT_TRUE(r.energy_jkg.empty());
  EXPECT_EQ(guidance::check_reference(r), guidance::ReferenceError::NotValid);
}

// Partial steps (trajectory_update.sensitivity.partial_steps): an entry error whose full step
// Theta rejects is corrected part of the way; the published trajectory starts at p_r + a (p - p_r)
// (here p_r is the nominal entry, so its initial speed is v0 + a dv), and the verdict names the
// fraction; its energy axis starts at the estimate's energy and ends at the target energy as
// before (energy_anchor.hpp). With the key false the update is Theta's full step alone.
TEST_F(SensitivityReferenceTest, RejectedFullStepIsTakenPartOfTheWay) {
  scenario::Scenario full_only = *scenario_;
  full_only.guidance.trajectory_update.sensitivity.partial_steps = false;
  SensitivityReference whole(full_only, catalog_);
  SensitivityReference partial(*scenario_, catalog_);
  bool seen = false;
  for (double dv : {-100.0, -200.0, -300.0, -400.0, -600.0, -800.0}) {
    msg::NavEstimate n = entry_nav();
    n.velocity_mps += dv;
    n.energy_jkg = models::specific_energy(make_entry_problem(*scenario_).model().planet, n.altitude_m, n.velocity_mps);
    const msg::ReferenceTrajectory w = whole.update(n);
    if (w.valid) continue;
    const msg::ReferenceTrajectory r = partial.update(n);
    const trajectory_update::Verdict v = trajectory_update::parse_verdict(r.reason);
    if (!r.valid) {  // every fraction rejected too: the full step's verdict is reported
      EXPECT_EQ(r.reason, w.reason);
      continue;
    }
    const std::string tag = " of the step";
    ASSERT_GT(v.outcome.size(), tag.size()) << r.reason;
    EXPECT_EQ(v.outcome.substr(v.outcome.size() - tag.size()), tag) << r.reason;
    const double a = std::stod(v.outcome.substr(v.outcome.find(" at ") + 4));
    EXPECT_TRUE(a == 0.8 || a == 0.6 || a == 0.4 || a == 0.2) << r.reason;
    EXPECT_NEAR(r.velocity_mps.front(), scenario_->entry.velocity_mps + a * dv, 1e-6) << r.reason;
    EXPECT_NEAR(r.altitude_m.back(), scenario_->target.altitude_m, 1.0);
    EXPECT_EQ(r.energy_jkg.front(), n.energy_jkg);
    const double v_end = r.velocity_mps.back(), h_end = r.altitude_m.back();
    EXPECT_NEAR(r.energy_jkg.back(), models::specific_energy(make_entry_problem(*scenario_).model().planet, h_end, v_end),
                1e-9 * std::fabs(r.energy_jkg.back()));
    seen = true;
    break;
  }
  EXPECT_TRUE(seen) << "no entry error of the sweep had a rejected full step and an accepted partial one";
}

TEST_F(SensitivityReferenceTest, CatalogOfAnotherScenarioIsRefused) {
  scenario::Scenario other = *scenario_;
  other.target.longitude_deg = 11.0;
  try {
    SensitivityReference g(other, catalog_);
    FAIL() << "accepted a catalog prepared for another target";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("prepared for another scenario"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnc::nodes
