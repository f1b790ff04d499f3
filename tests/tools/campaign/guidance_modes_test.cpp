// The guidance modes: two_dof, two_dof_rotating, fixed_reference, open_loop, predictor_corrector and fixed_design configure the scenario as
// documented (one catalog file for both catalog modes), and the nominal bank profile flown open
// loop on the undispersed entry reaches the target about as well as the drag tracker does.
#include <gtest/gtest.h>

#include <limits>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "gnc/campaign/guidance_modes.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"

namespace gc = gnc::campaign;

TEST(CampaignModes, NominalBankProfileFlownOpenLoopReachesTheTarget) {
  const gnc::scenario::Scenario nominal = gnc::nodes::load_run_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  const std::vector<gc::GuidanceMode> modes = gc::make_modes({"open_loop", "fixed_reference", "two_dof"}, nominal);
  ASSERT_EQ(modes.size(), 3u);
  gnc::scenario::Scenario open = nominal, fixed = nominal, two = nominal;
  modes[0].configure(open);
  modes[1].configure(fixed);
  modes[2].configure(two);
  EXPECT_EQ(open.guidance.trajectory_update.mode, gnc::scenario::UpdateMode::OpenLoop);
  EXPECT_EQ(fixed.guidance.trajectory_update.mode, gnc::scenario::UpdateMode::Fixed);
  EXPECT_EQ(fixed.guidance.trajectory_update.fixed_reference, gnc::scenario::FixedReference::Catalog);
  EXPECT_EQ(two.guidance.trajectory_update.mode, gnc::scenario::UpdateMode::Sensitivity);
  EXPECT_EQ(two.guidance.trajectory_update.catalog, fixed.guidance.trajectory_update.catalog);
  EXPECT_TRUE(std::filesystem::exists(two.guidance.trajectory_update.catalog)) << two.guidance.trajectory_update.catalog;
  const auto& sched = open.guidance.open_loop.schedule;
  ASSERT_GT(sched.size(), 100u);
  for (size_t i = 1; i < sched.size(); ++i) ASSERT_GT(sched[i].time_s, sched[i - 1].time_s);
  const gnc::nodes::RunSummary o = gnc::launch::run_in_process(open).summary;
  const gnc::nodes::RunSummary f = gnc::launch::run_in_process(fixed).summary;
  ASSERT_EQ(o.result.status, gnc::msg::RunStatus::Completed);
  std::printf("open loop miss %.3f km (down %.3f, cross %.3f), tracker %.3f km\n", o.miss.horizontal_km,
              o.miss.downrange_km, o.miss.crossrange_km, f.miss.horizontal_km);
  EXPECT_LT(o.miss.horizontal_km, 2.5);  // measured 1.89 km
  // Tracking the catalog's nominal optimal trajectory: 4.98 km short with constant energy-domain
  // gains, 13.55 km long since the tracker's time-domain frequency cap (
  // docs/drag_tracking.md: the capped loop tracks the profile's late part more loosely; the
  // design reference of docs/reference_design.md gives 0.4 km).
  EXPECT_LT(f.miss.horizontal_km, 15.0);
}

TEST(CampaignModes, FixedDesignTracksTheClassicalReference) {
  const gnc::scenario::Scenario nominal = gnc::nodes::load_run_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  gnc::scenario::Scenario s = nominal;
  s.guidance.trajectory_update.fixed_reference = gnc::scenario::FixedReference::Catalog;  // undone by the mode
  s.guidance.trajectory_update.mode = gnc::scenario::UpdateMode::OpenLoop;
  gc::make_modes({"fixed_design"}, nominal).at(0).configure(s);
  EXPECT_EQ(s.guidance.trajectory_update.mode, gnc::scenario::UpdateMode::Fixed);
  EXPECT_EQ(s.guidance.trajectory_update.fixed_reference, gnc::scenario::FixedReference::Design);
  const gnc::nodes::RunSummary r = gnc::launch::run_in_process(s).summary;
  ASSERT_EQ(r.result.status, gnc::msg::RunStatus::Completed);
  EXPECT_LT(r.miss.horizontal_km, 0.5);  // the README's nominal run: 0.28 km
}

// predictor_corrector flies its plans directly: the tracker's drag feedback never engages, so the
// command is the plan's u_ref(E) (docs/predictor_corrector.md), and the nominal entry ends at the
// target (measured 0.21 km).
TEST(CampaignModes, PredictorCorrectorFliesThePlanDirectly) {
  const gnc::scenario::Scenario nominal = gnc::nodes::load_run_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  gnc::scenario::Scenario s = nominal;
  gc::make_modes({"predictor_corrector"}, nominal).at(0).configure(s);
  EXPECT_EQ(s.guidance.trajectory_update.mode, gnc::scenario::UpdateMode::PredictorCorrector);
  EXPECT_FALSE(s.guidance.tracking.drag_feedback);
  EXPECT_EQ(gnc::nodes::make_tracker_config(s).engage_drag_mps2, std::numeric_limits<double>::infinity());
  EXPECT_LT(gnc::nodes::make_tracker_config(nominal).engage_drag_mps2, 10.0);
  const gnc::nodes::RunSummary r = gnc::launch::run_in_process(s).summary;
  ASSERT_EQ(r.result.status, gnc::msg::RunStatus::Completed);
  EXPECT_LT(r.miss.horizontal_km, 1.0);
}

// hybrid: Theta's full step, else the predictor-corrector's plan, flown directly; on the nominal
// entry it ends at the target like predictor_corrector.
TEST(CampaignModes, HybridFallsBackOnThePredictorCorrector) {
  const gnc::scenario::Scenario nominal = gnc::nodes::load_run_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  gnc::scenario::Scenario s = nominal;
  gc::make_modes({"hybrid"}, nominal).at(0).configure(s);
  const gnc::scenario::TrajectoryUpdate& u = s.guidance.trajectory_update;
  EXPECT_EQ(u.mode, gnc::scenario::UpdateMode::Sensitivity);
  EXPECT_NE(u.catalog, "auto");  // the campaign's resolved file
  EXPECT_FALSE(u.sensitivity.partial_steps);
  EXPECT_TRUE(u.sensitivity.predictor_corrector_fallback);
  EXPECT_FALSE(s.guidance.tracking.drag_feedback);
  const gnc::nodes::RunSummary r = gnc::launch::run_in_process(s).summary;
  ASSERT_EQ(r.result.status, gnc::msg::RunStatus::Completed);
  EXPECT_GT(r.updates.accepted + r.updates.rejected, 0u);
  EXPECT_LT(r.miss.horizontal_km, 1.0);
}

// two_dof_rotating: two_dof on the catalog of the rotating planet with J2; two_dof keeps the base
// scenario's planet model (the thesis's by default). With a named catalog neither prepares
// anything (the launcher's check then refuses a file of the other model, CatalogCache tests).
TEST(CampaignModes, TwoDofRotatingPlansOnTheRotatingPlanet) {
  gnc::scenario::Scenario base = gnc::nodes::load_run_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  base.guidance.trajectory_update.catalog = "/some/where/c.gnccat";
  const std::vector<gc::GuidanceMode> modes = gc::make_modes({"two_dof", "two_dof_rotating"}, base);
  gnc::scenario::Scenario thesis = base, rotating = base;
  modes.at(0).configure(thesis);
  modes.at(1).configure(rotating);
  EXPECT_EQ(modes.at(1).name, "two_dof_rotating");
  EXPECT_EQ(thesis.guidance.trajectory_update.catalog_planet, gnc::scenario::CatalogPlanet::NonRotating);
  EXPECT_EQ(rotating.guidance.trajectory_update.catalog_planet, gnc::scenario::CatalogPlanet::RotatingJ2);
  EXPECT_EQ(rotating.guidance.trajectory_update.mode, gnc::scenario::UpdateMode::Sensitivity);
  EXPECT_EQ(rotating.guidance.trajectory_update.catalog, "/some/where/c.gnccat");
}

TEST(CampaignModes, UnknownOrRepeatedModesAreRefused) {
  const gnc::scenario::Scenario s;
  EXPECT_THROW(gc::make_modes({"nonsense"}, s), std::invalid_argument);
  EXPECT_THROW(gc::make_modes({"two_dof", "nonsense"}, s), std::invalid_argument);  // before any preparation
  EXPECT_THROW(gc::make_modes({"two_dof", "two_dof"}, s), std::invalid_argument);
  EXPECT_THROW(gc::make_modes({"fixed_reference", "fixed_reference"}, s), std::invalid_argument);
  EXPECT_THROW(gc::make_modes({}, s), std::invalid_argument);
}
