// Bad input stopped at the door by the scenario library: a scenario that is not a regular file or
// is too large (checked before it is read), tables that are not valid or do not cover the flight
// (reported at the key that names them, with the table's file, line and column), a catalog that
// is not a regular file, and physically meaningless values.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "temp_dir.hpp"
#include "expect_error.hpp"

namespace gnc::scenario::test {
namespace {

namespace fs = std::filesystem;

TEST(InputFiles, ScenarioMustBeARegularFileWithinTheLimit) {
  const gnc::test::TempDir d("scenario_input_test");
  ScenarioError e = error_of([&] { load_scenario(d.path.string()); });
  EXPECT_EQ(std::string(e.what()), d.path.string() + ": a directory, not a regular file: refused as a scenario file");
  const fs::path fifo = d.path / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  e = error_of([&] { load_scenario(fifo.string()); });  // returns at once: no writer is waited for
  EXPECT_EQ(std::string(e.what()), fifo.string() + ": a FIFO, not a regular file: refused as a scenario file");
  e = error_of([] { load_scenario("/dev/zero"); });
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(std::string(e.what()), "/dev/zero: a character device, not a regular file: refused as a scenario file");
  const std::string big = d.file("big.yaml", "seed: 1\n");
  fs::resize_file(big, 31u * 1024u * 1024u);
  e = error_of([&] { load_scenario(big); });
  EXPECT_EQ(std::string(e.what()), big + ": 31.0 MiB, larger than the 1 MiB a scenario file may have");
}

TEST(InputFiles, TableErrorsNameTheKeyAndTheTablesLineAndColumn) {
  const gnc::test::TempDir d("scenario_input_test");
  d.file("atm.csv", "altitude_m,density_kgm3,sound_speed_mps\n0,0.02,240\n100000,nan,200\n");
  ScenarioError e = error_of([&] { parse_scenario("atmosphere:\n  table: atm.csv\n", "t.yaml", d.path.string()); });
  EXPECT_EQ(std::string(e.what()), "t.yaml:2:10: atmosphere.table: " + (d.path / "atm.csv").string() +
                                       ":3: column density_kgm3: must be a finite number, got 'nan'");
  d.file("aero.csv", "mach,cd\n1,1.3\n");
  e = error_of([&] { parse_scenario("aerodynamics: {table: aero.csv}\n", "t.yaml", d.path.string()); });
  EXPECT_EQ(e.key(), "aerodynamics.table");
  EXPECT_NE(std::string(e.what()).find("aero.csv:1: header: missing column cl"), std::string::npos) << e.what();
  d.file("wind.csv", "altitude_m,north_mps,east_mps\n0,0,0\n100,1e9,0\n");
  e = error_of([&] { parse_scenario("wind: {model: table, table: wind.csv}\n", "t.yaml", d.path.string()); });
  EXPECT_EQ(e.key(), "wind.table");
  EXPECT_NE(std::string(e.what()).find("wind.csv:3: column north_mps: must be >= -500 and <= 500, got 1e9"),
            std::string::npos)
      << e.what();
}

TEST(InputFiles, TablesMustCoverTheFlight) {
  const gnc::test::TempDir d("scenario_input_test");
  d.file("atm3m.csv", "altitude_m,density_kgm3,sound_speed_mps\n0,0.02,240\n1,0.019,240\n2,0.018,240\n3,0.017,240\n");
  ScenarioError e = error_of([&] { parse_scenario("atmosphere: {table: atm3m.csv}\n", "t.yaml", d.path.string()); });
  EXPECT_EQ(std::string(e.what()), "t.yaml:1:21: atmosphere.table: " + (d.path / "atm3m.csv").string() +
                                       ": column altitude_m covers 0 .. 3 m, the flight needs 5000 m "
                                       "(stop.altitude_floor_m) .. 120000 m (entry)");
  d.file("aero.csv", "mach,cd,cl\n2,1.5,0.3\n5,1.6,0.32\n10,1.6,0.33\n20,1.65,0.33\n");
  e = error_of([&] { parse_scenario("aerodynamics: {table: aero.csv}\n", "t.yaml", d.path.string()); });
  EXPECT_EQ(e.key(), "aerodynamics.table");
  EXPECT_NE(std::string(e.what()).find(": column mach covers 2 .. 20, the flight needs "), std::string::npos) << e.what();
  d.file("wind.csv", "altitude_m,north_mps,east_mps\n6000,0,0\n130000,1,0\n");
  e = error_of([&] { parse_scenario("wind: {model: table, table: wind.csv}\n", "t.yaml", d.path.string()); });
  EXPECT_EQ(e.key(), "wind.table");
  EXPECT_NE(std::string(e.what()).find("covers 6000 .. 130000 m, the flight needs 5000 m"), std::string::npos) << e.what();
  // The perturbed entry counts: 125 km is above a table that ends at 122 km.
  d.file("atm.csv", "altitude_m,density_kgm3,sound_speed_mps\n0,0.02,240\n40000,0.001,220\n80000,1e-5,190\n122000,1e-8,170\n");
  EXPECT_NO_THROW(parse_scenario("atmosphere: {table: atm.csv}\n", "t.yaml", d.path.string()));
  e = error_of([&] {
    parse_scenario("atmosphere: {table: atm.csv}\nperturbations: {altitude_m: 5000}\n", "t.yaml", d.path.string());
  });
  EXPECT_NE(std::string(e.what()).find(".. 125000 m (entry)"), std::string::npos) << e.what();
}

TEST(InputFiles, CatalogMustBeARegularFile) {
  const gnc::test::TempDir d("scenario_input_test");
  const fs::path fifo = d.path / "c.gnccat";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ScenarioError e = error_of([&] {
    parse_scenario("guidance:\n  trajectory_update: {mode: sensitivity, catalog: c.gnccat}\n", "t.yaml", d.path.string());
  });
  EXPECT_EQ(std::string(e.what()), "t.yaml:2:51: guidance.trajectory_update.catalog: " + fifo.string() +
                                       ": a FIFO, not a regular file: refused as a catalog file");
}

TEST(InputFiles, PhysicallyMeaninglessValuesAreRefused) {
  EXPECT_EQ(std::string(text_error("simulation: {rate_hz: 1e9}\n").what()),
            "t.yaml:1:23: simulation.rate_hz: must be > 0 and <= 1000, got 1e9");
  EXPECT_EQ(std::string(text_error("vehicle: {mass_kg: 1e300}\n").what()),
            "t.yaml:1:20: vehicle.mass_kg: must be > 0 and <= 100000, got 1e300");
  EXPECT_EQ(text_error("transport: {timeout_s: 1e7}\n").key(), "transport.timeout_s");
  EXPECT_EQ(text_error("guidance: {tracking: {parameters: {damping: 1e6}}}\n").key(),
            "guidance.tracking.parameters.damping");
}

}  // namespace
}  // namespace gnc::scenario::test
