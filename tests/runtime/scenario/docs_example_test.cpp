// The example at the top of docs/scenario.md is a valid scenario and means what it says.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "expect_error.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::scenario::test {
namespace {

std::string first_yaml_block(const std::string& markdown) {
  const std::string open = "```yaml\n";
  size_t begin = markdown.find(open);
  if (begin == std::string::npos) return "";
  begin += open.size();
  return markdown.substr(begin, markdown.find("```", begin) - begin);
}

TEST(DocsExample, ParsesAsDescribed) {
  std::ifstream in(GNC_DOCS_SCENARIO_MD);
  std::stringstream md;
  md << in.rdbuf();
  std::string yaml = first_yaml_block(md.str());
  ASSERT_FALSE(yaml.empty());
  Scenario s = parse_scenario(yaml, "docs/scenario.md", ".");
  EXPECT_EQ(s.name, "mpl_dispersed");
  EXPECT_EQ(s.output.dir, "out/mpl_dispersed");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(perturbed_entry(s).flight_path_deg, -14.3);
  EXPECT_EQ(perturbed_mass_kg(s), 1030.0);
  EXPECT_EQ(s.atmosphere.blend, -1.0);
  EXPECT_EQ(s.imu.drag_noise_mps2, 0.005);
  EXPECT_EQ(s.guidance.trajectory_update.mode, UpdateMode::OpenLoop);
  EXPECT_EQ(open_loop_bank_deg(s.guidance.open_loop, 200.0), 40.0);
}

}  // namespace
}  // namespace gnc::scenario::test
