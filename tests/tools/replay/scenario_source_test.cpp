// --set overrides edit the YAML tree; the loader then validates them like any scenario key.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "gnc/replay/scenario_source.hpp"
#include "replay_test_util.hpp"

namespace gnc::replay {
namespace {

TEST(Overrides, SetNestedValuesAndCreateMaps) {
  const std::string y = apply_overrides("a:\n  b: 1\nc: x\n", {"a.b=2.5", "a.d.e=7", "c=hello"});
  const YAML::Node n = YAML::Load(y);
  EXPECT_DOUBLE_EQ(n["a"]["b"].as<double>(), 2.5);
  EXPECT_EQ(n["a"]["d"]["e"].as<int>(), 7);
  EXPECT_EQ(n["c"].as<std::string>(), "hello");
}

TEST(Overrides, BadOverridesNameThemselves) {
  EXPECT_THROW(apply_overrides("a: 1\n", {"a"}), std::invalid_argument);
  EXPECT_THROW(apply_overrides("a: 1\n", {"=3"}), std::invalid_argument);
  EXPECT_THROW(apply_overrides("a: 1\n", {"a..b=3"}), std::invalid_argument);
  try {
    apply_overrides("a: 1\n", {"a.b=3"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a.b=3"), std::string::npos) << e.what();
  }
}

TEST(PrepareScenario, OverrideReachesTheScenarioAndBadKeyIsReported) {
  gnc_test::TempDir d;
  const PreparedScenario p =
      prepare_scenario(gnc_test::scenario_file("mpl_nominal"), nullptr, {"guidance.tracking.parameters.damping=0.9"}, d.path());
  EXPECT_DOUBLE_EQ(*p.scenario.guidance.tracking.parameters.damping, 0.9);
  try {
    prepare_scenario(gnc_test::scenario_file("mpl_nominal"), nullptr, {"guidance.tracking.parameters.dampng=0.9"}, d.path());
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("dampng"), std::string::npos) << e.what();
  }
  EXPECT_THROW(prepare_scenario("", nullptr, {}, d.path()), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::replay
