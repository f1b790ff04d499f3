// The scenarios shipped in scenarios/ load and say what their comments say.
#include <gtest/gtest.h>

#include "expect_error.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::scenario::test {
namespace {

const std::string kScenarios = GNC_SCENARIOS_DIR;

TEST(ShippedScenarios, MplNominalIsTable61WithFixedReference) {
  Scenario s = load_scenario(kScenarios + "/mpl_nominal.yaml");
  EXPECT_EQ(s.name, "mpl_nominal");
  EXPECT_EQ(s.entry.altitude_m, 120000.0);
  EXPECT_EQ(s.entry.longitude_deg, 0.0);
  EXPECT_EQ(s.entry.latitude_deg, 25.0);
  EXPECT_EQ(s.entry.velocity_mps, 5440.8);
  EXPECT_EQ(s.entry.flight_path_deg, -14.5);
  EXPECT_EQ(s.entry.heading_deg, 97.4);
  EXPECT_EQ(s.target.altitude_m, 10000.0);
  EXPECT_EQ(s.target.longitude_deg, 11.3);
  EXPECT_EQ(s.target.latitude_deg, 23.3);
  EXPECT_EQ(s.guidance.trajectory_update.mode, UpdateMode::Fixed);
  EXPECT_EQ(s.perturbations.altitude_m, 0.0);
  EXPECT_EQ(s.imu.drag_noise_mps2, 0.0);
  // Spelling out the defaults changes nothing but the name-derived fields.
  Scenario d = parse_scenario("", "mpl_nominal.yaml", kScenarios);
  EXPECT_EQ(s, d);
}

TEST(ShippedScenarios, MplOpenLoopFliesConstant40Deg) {
  Scenario s = load_scenario(kScenarios + "/mpl_open_loop.yaml");
  EXPECT_EQ(s.name, "mpl_open_loop");
  EXPECT_EQ(s.guidance.trajectory_update.mode, UpdateMode::OpenLoop);
  EXPECT_TRUE(s.guidance.open_loop.schedule.empty());
  EXPECT_EQ(open_loop_bank_deg(s.guidance.open_loop, 250.0), 40.0);
  EXPECT_EQ(s.entry.velocity_mps, 5440.8);
}

}  // namespace
}  // namespace gnc::scenario::test
