// Each bad-input class of the brief, from a fixture file: exact file:line:column: key message.
#include <gtest/gtest.h>

#include <filesystem>

#include "expect_error.hpp"

namespace gnc::scenario::test {
namespace {

const std::string kData = GNC_SCENARIO_TEST_DATA;

ScenarioError file_error(const std::string& name) {
  return error_of([&] { load_scenario(kData + "/" + name); });
}

void expect_at(const ScenarioError& e, const std::string& name, int line, int column, const std::string& key) {
  EXPECT_EQ(e.file(), kData + "/" + name);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), column) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
}

TEST(BadInputFile, MalformedYamlNamesTheSyntaxErrorPlace) {
  ScenarioError e = file_error("malformed.yaml");
  expect_at(e, "malformed.yaml", 5, 8, "");
  EXPECT_EQ(std::string(e.what()), kData + "/malformed.yaml:5:8: YAML syntax error: end of sequence flow not found");
}

TEST(BadInputFile, UnknownKeySuggestsTheClosestName) {
  ScenarioError e = file_error("unknown_key.yaml");
  expect_at(e, "unknown_key.yaml", 4, 3, "vehicle.refrence_area_m2");
  EXPECT_EQ(std::string(e.what()), kData +
                                       "/unknown_key.yaml:4:3: vehicle.refrence_area_m2: unknown key (did you mean "
                                       "'reference_area_m2'?)");
}

TEST(BadInputFile, WrongType) {
  ScenarioError e = file_error("wrong_type.yaml");
  expect_at(e, "wrong_type.yaml", 3, 12, "vehicle.mass_kg");
  EXPECT_EQ(std::string(e.what()), kData + "/wrong_type.yaml:3:12: vehicle.mass_kg: expected a number, got heavy");
}

TEST(BadInputFile, NegativeMass) {
  ScenarioError e = file_error("negative_mass.yaml");
  expect_at(e, "negative_mass.yaml", 5, 12, "vehicle.mass_kg");
  EXPECT_EQ(std::string(e.what()), kData + "/negative_mass.yaml:5:12: vehicle.mass_kg: must be > 0 and <= 100000, got -3");
}

TEST(BadInputFile, EntryAbove200Km) {
  ScenarioError e = file_error("entry_too_high.yaml");
  expect_at(e, "entry_too_high.yaml", 4, 15, "entry.altitude_m");
  EXPECT_EQ(std::string(e.what()),
            kData + "/entry_too_high.yaml:4:15: entry.altitude_m: must be > 0 and <= 200000, got 250000");
}

TEST(BadInputFile, NaN) {
  ScenarioError e = file_error("nan.yaml");
  expect_at(e, "nan.yaml", 3, 17, "entry.velocity_mps");
  EXPECT_EQ(std::string(e.what()), kData + "/nan.yaml:3:17: entry.velocity_mps: must be a finite number, got .nan");
}

TEST(BadInputFile, RateOfZeroHertz) {
  ScenarioError e = file_error("rate_zero.yaml");
  expect_at(e, "rate_zero.yaml", 4, 12, "simulation.rate_hz");
  EXPECT_EQ(std::string(e.what()), kData + "/rate_zero.yaml:4:12: simulation.rate_hz: must be > 0 and <= 1000, got 0");
}

TEST(BadInputFile, MissingTableFileNamesTheKeyAndResolvedPath) {
  ScenarioError e = file_error("missing_table.yaml");
  expect_at(e, "missing_table.yaml", 3, 10, "atmosphere.table");
  EXPECT_NE(std::string(e.what()).find("/scenario/data/tables/no_such_atmosphere.csv: cannot open the table file: No "
                                       "such file or directory"),
            std::string::npos)
      << e.what();
}

TEST(BadInputFile, OpenLoopTimesOutOfOrder) {
  ScenarioError e = file_error("open_loop_order.yaml");
  expect_at(e, "open_loop_order.yaml", 6, 37, "guidance.open_loop.bank_deg[2][0]");
  EXPECT_EQ(std::string(e.what()), kData +
                                       "/open_loop_order.yaml:6:37: guidance.open_loop.bank_deg[2][0]: times must "
                                       "increase, got 50 after 100");
}

TEST(BadInputFile, DomainIdOutOfRange) {
  ScenarioError e = file_error("domain_id.yaml");
  expect_at(e, "domain_id.yaml", 3, 14, "transport.domain_id");
  EXPECT_EQ(std::string(e.what()),
            kData + "/domain_id.yaml:3:14: transport.domain_id: must be auto or an integer in [0, 232], got 233");
}

TEST(BadInputFile, MissingCatalogOfTheSensitivityMode) {
  ScenarioError e = file_error("missing_catalog.yaml");
  expect_at(e, "missing_catalog.yaml", 5, 14, "guidance.trajectory_update.catalog");
  const std::string path = (std::filesystem::absolute(kData) / "catalogs/none.gnccat").lexically_normal().string();
  EXPECT_EQ(std::string(e.what()), kData + "/missing_catalog.yaml:5:14: guidance.trajectory_update.catalog: " + path +
                                           ": cannot open the catalog file: No such file or directory");
}

TEST(BadInputFile, MissingCatalogIsFineWhereNoModeReadsIt) {
  // mode fixed with the designed reference, and open_loop, never read the catalog.
  EXPECT_NO_THROW(parse_scenario("guidance: {trajectory_update: {catalog: none.gnccat}}\n", "t.yaml", kData));
  EXPECT_NO_THROW(parse_scenario("guidance: {trajectory_update: {mode: open_loop, catalog: none.gnccat,"
                                 " fixed_reference: catalog}}\n", "t.yaml", kData));
  ScenarioError e = error_of([] {
    parse_scenario("guidance: {trajectory_update: {catalog: none.gnccat, fixed_reference: catalog}}\n", "t.yaml", kData);
  });
  EXPECT_EQ(e.key(), "guidance.trajectory_update.catalog");
}

TEST(BadInputFile, MissingScenarioFile) {
  ScenarioError e = file_error("no_such_scenario.yaml");
  expect_at(e, "no_such_scenario.yaml", 0, 0, "");
  EXPECT_EQ(std::string(e.what()),
            kData + "/no_such_scenario.yaml: cannot open the scenario file: No such file or directory");
}

}  // namespace
}  // namespace gnc::scenario::test
