// `--drive NODE --compare` in process: a recorded nominal run replayed into an unchanged node
// gives no difference; with a changed gain the first differing tick is the tick at which a full
// closed-loop run with that gain first departs from the nominal one (before that tick both runs
// saw identical inputs, so the open-loop replay must depart at the same tick).
#include <gtest/gtest.h>

#include "gnc/replay/drive.hpp"
#include "gnc/replay/scenario_source.hpp"
#include "replay_test_util.hpp"

namespace gnc::replay {
namespace {

using gnc_test::TempDir;

class DriveInProcess : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    gnc_test::record_in_process("mpl_nominal", {}, dir_->file("nominal.mcap"));
    nominal_ = new Recording(load_recording(dir_->file("nominal.mcap")));
  }
  static void TearDownTestSuite() {
    delete nominal_;
    delete dir_;
  }

  DriveResult drive_nominal(msg::NodeId node, const std::vector<std::string>& overrides) {
    TempDir work;
    const PreparedScenario p = prepare_scenario("", &*nominal_->scenario_yaml, overrides, work.path());
    DriveOptions o;
    o.node = node;
    return drive(*nominal_, p.scenario, o);
  }

  // The closed-loop reference: the first tick at which a run with `overrides` departs.
  long closed_loop_first_tick(const std::vector<std::string>& overrides, msg::Topic topic) {
    TempDir d;
    gnc_test::record_in_process("mpl_nominal", overrides, d.file("changed.mcap"));
    return gnc_test::first_differing_tick(*nominal_, load_recording(d.file("changed.mcap")), topic);
  }

  static TempDir* dir_;
  static Recording* nominal_;
};

TempDir* DriveInProcess::dir_ = nullptr;
Recording* DriveInProcess::nominal_ = nullptr;

TEST_F(DriveInProcess, RecordingHoldsTheScenario) {
  ASSERT_TRUE(nominal_->scenario_yaml.has_value());
  EXPECT_NE(nominal_->scenario_yaml->find("mpl_nominal"), std::string::npos);
}

TEST_F(DriveInProcess, UnchangedNodesReportNoDifference) {
  for (msg::NodeId node : {msg::NodeId::DragTracking, msg::NodeId::Navigation, msg::NodeId::TrajectoryUpdate}) {
    const DriveResult r = drive_nominal(node, {});
    EXPECT_TRUE(r.failure.empty()) << msg::node_name(node) << ": " << r.failure;
    EXPECT_TRUE(r.comparison.identical()) << msg::node_name(node) << "\n" << comparison_text(r.comparison);
    EXPECT_GT(r.comparison.compared, 2u) << msg::node_name(node);
    EXPECT_GT(r.ticks, 100u);
  }
}

TEST_F(DriveInProcess, ChangedTrackingGainGivesTheFirstDifferingTick) {
  const std::vector<std::string> gain = {"guidance.tracking.parameters.damping=0.9"};
  const long expected = closed_loop_first_tick(gain, msg::Topic::BankCommand);
  ASSERT_GE(expected, 0) << "the gain changes nothing in closed loop";
  const DriveResult r = drive_nominal(msg::NodeId::DragTracking, gain);
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_FALSE(r.comparison.identical());
  ASSERT_TRUE(r.comparison.first_tick.has_value());
  EXPECT_EQ(*r.comparison.first_tick, expected) << comparison_text(r.comparison);
  EXPECT_EQ(r.comparison.missing, 0u);
  EXPECT_EQ(r.comparison.extra, 0u);
  EXPECT_GT(r.comparison.fields.at("gnc/bank_command.bank_cmd_rad").max_abs, 0.0);
  EXPECT_EQ(r.comparison.fields.count("gnc/bank_command.tick"), 0u);
}

TEST_F(DriveInProcess, ChangedNavigationSettingGivesTheFirstDifferingTick) {
  const std::vector<std::string> change = {"navigation.ekf.process_noise=1e-4"};
  const long expected = closed_loop_first_tick(change, msg::Topic::NavEstimate);
  ASSERT_GE(expected, 0) << "the change changes nothing in closed loop";
  const DriveResult r = drive_nominal(msg::NodeId::Navigation, change);
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_TRUE(r.comparison.first_tick.has_value());
  EXPECT_EQ(*r.comparison.first_tick, expected) << comparison_text(r.comparison);
  EXPECT_GT(r.comparison.fields.count("gnc/nav_estimate.drag_factor_var"), 0u) << comparison_text(r.comparison);
}

TEST(Drive, EnvironmentCannotBeDriven) {
  EXPECT_THROW(drivable_node("environment"), std::invalid_argument);
  EXPECT_EQ(drivable_node("drag-tracking"), msg::NodeId::DragTracking);
  EXPECT_EQ(drivable_node("trajectory_update"), msg::NodeId::TrajectoryUpdate);
}

}  // namespace
}  // namespace gnc::replay
