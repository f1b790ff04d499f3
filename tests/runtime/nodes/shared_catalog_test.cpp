// The prepared catalog a node reads (shared_catalog.hpp): `auto` is refused (the launcher
// resolves it), a corrupt catalog file is refused naming the key and file, the runs of a
// process share one decoded catalog until the file changes, and the launcher's check refuses a
// catalog of another problem at the scenario's file:line:column: key.
#include "temp_dir.hpp"
#include "gnc/nodes/shared_catalog.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/scenario/load.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::nodes {
namespace {

namespace fs = std::filesystem;

scenario::Scenario parsed(const std::string& yaml) { return scenario::parse_scenario(yaml, "t.yaml", "."); }

TEST(SharedCatalog, AutoIsRefusedNamingTheKey) {
  const scenario::Scenario s = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  try {
    load_catalog(s);
    FAIL() << "an auto catalog was read by a node";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("guidance.trajectory_update.catalog: auto is prepared before the nodes start"), std::string::npos) << m;
  }
}

TEST(SharedCatalog, CorruptFileIsRefusedNamingKeyAndFile) {
  const gnc::test::TempDir tmp("shared_catalog_test");
  const fs::path file = tmp.path / "corrupt.gnccat";
  std::ofstream(file) << "not a catalog";
  scenario::Scenario s = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  s.guidance.trajectory_update.catalog = file.string();
  try {
    load_catalog(s);
    FAIL() << "a corrupt catalog was read";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("guidance.trajectory_update.catalog"), std::string::npos) << m;
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
  }
}

TEST(SharedCatalog, RunsShareOneDecodedCatalogUntilTheFileChanges) {
  const gnc::test::TempDir tmp("shared_catalog_test");
  const fs::path file = tmp.path / "shared.gnccat";
  scenario::Scenario s = parsed("guidance: {trajectory_update: {mode: sensitivity}}\n");
  s.guidance.trajectory_update.catalog = file.string();
  feedback_analysis::RocketCarCatalogOptions six;
  feedback_law::write_catalog_file(file, feedback_analysis::rocket_car_catalog(six));
  const auto a = load_catalog(s);
  const auto b = load_catalog(s);
  EXPECT_EQ(a.get(), b.get());  // decoded once
  EXPECT_EQ(a->references.size(), 6u);
  feedback_analysis::RocketCarCatalogOptions four = six;
  four.references = 4;
  feedback_law::write_catalog_file(file, feedback_analysis::rocket_car_catalog(four));  // another size
  const auto c = load_catalog(s);
  EXPECT_NE(c.get(), a.get());
  EXPECT_EQ(c->references.size(), 4u);
  EXPECT_EQ(a->references.size(), 6u);  // a run holding the old catalog keeps it intact
}

TEST(SharedCatalog, ACatalogOfAnotherProblemIsRefusedAtTheKey) {
  const gnc::test::TempDir tmp("shared_catalog_test");
  const fs::path file = tmp.path / "rocket_car.gnccat";
  const feedback_law::Catalog rocket_car = feedback_analysis::rocket_car_catalog({});
  feedback_law::write_catalog_file(file, rocket_car);
  scenario::KeyPlaces places;
  const scenario::Scenario s = scenario::parse_scenario(
      "guidance:\n  trajectory_update:\n    mode: sensitivity\n    catalog: " + file.string() + "\n", "t.yaml", ".", &places);
  const std::string unfit = catalog_mismatch(rocket_car, s);
  EXPECT_NE(unfit.find("does not fit the entry problem"), std::string::npos) << unfit;
  EXPECT_EQ(catalog_problem(s), file.string() + ": " + unfit);
  try {
    check_catalog(s, places);
    FAIL() << "a catalog of another problem passed the check";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "t.yaml:4:14: guidance.trajectory_update.catalog: " + file.string() + ": " + unfit);
  }
}

}  // namespace
}  // namespace gnc::nodes
