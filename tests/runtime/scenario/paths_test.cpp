// Relative table paths resolve against the scenario file's folder, not the working directory.
#include <filesystem>

#include <gtest/gtest.h>

#include "expect_error.hpp"

namespace gnc::scenario::test {
namespace {

namespace fs = std::filesystem;
const std::string kData = GNC_SCENARIO_TEST_DATA;

// Runs in another working directory and restores the old one, also on an exception.
struct InDirectory {
  explicit InDirectory(const fs::path& dir) : old(fs::current_path()) { fs::current_path(dir); }
  ~InDirectory() { fs::current_path(old); }
  fs::path old;
};

TEST(Paths, RelativeTablesResolveAgainstTheScenarioFolder) {
  const std::string file = fs::absolute(kData + "/relative_tables.yaml").string();
  Scenario s;
  {
    InDirectory elsewhere(fs::temp_directory_path());  // somewhere the tables are not
    s = load_scenario(file);
  }
  fs::path data = fs::absolute(kData).lexically_normal();
  EXPECT_EQ(s.atmosphere.table, (data / "tables/atmosphere.csv").string());
  EXPECT_EQ(s.aerodynamics.table, (data / "tables/aerodynamics.csv").string());
  EXPECT_EQ(s.wind.table, (data / "tables/wind.csv").string());
  EXPECT_TRUE(fs::is_regular_file(s.atmosphere.table));
}

TEST(Paths, RelativeCatalogResolvesAgainstTheScenarioFolder) {
  Scenario s = parse_scenario("guidance: {trajectory_update: {catalog: ../c/n.gnccat}}\n", "x.yaml", kData + "/tables");
  EXPECT_EQ(s.guidance.trajectory_update.catalog, (fs::absolute(kData) / "c/n.gnccat").lexically_normal().string());
  s = parse_scenario("guidance: {trajectory_update: {catalog: auto}}\n", "x.yaml", kData);
  EXPECT_EQ(s.guidance.trajectory_update.catalog, "auto");
}

TEST(Paths, ParseResolvesAgainstTheGivenBaseDir) {
  Scenario s = parse_scenario("atmosphere: {table: atmosphere.csv}\n", "x.yaml", kData + "/tables");
  EXPECT_EQ(s.atmosphere.table, (fs::absolute(kData) / "tables/atmosphere.csv").lexically_normal().string());
  ScenarioError e = error_of([] { parse_scenario("atmosphere: {table: atmosphere.csv}\n", "x.yaml", kData); });
  EXPECT_EQ(e.key(), "atmosphere.table");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 21);
}

TEST(Paths, AbsolutePathsStayAndBuiltinIsNoPath) {
  std::string abs = (fs::absolute(kData) / "tables/wind.csv").lexically_normal().string();
  Scenario s = parse_scenario("wind: {model: table, table: " + abs + "}\n", "x.yaml", "/elsewhere");
  EXPECT_EQ(s.wind.table, abs);
  EXPECT_EQ(parse_scenario("aerodynamics: {table: builtin}\n", "x.yaml", "/elsewhere").aerodynamics.table, "builtin");
}

TEST(Paths, BlendAndVariantNeedTheBuiltinAtmosphere) {
  ScenarioError e = error_of(
      [] { parse_scenario("atmosphere:\n  table: tables/atmosphere.csv\n  blend: 0.5\n", "x.yaml", kData); });
  EXPECT_EQ(e.key(), "atmosphere.blend");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(std::string(e.what()), "x.yaml:3:10: atmosphere.blend: applies to table: builtin only");
}

}  // namespace
}  // namespace gnc::scenario::test
