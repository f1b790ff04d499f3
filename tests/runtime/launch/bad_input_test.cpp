// Bad input stopped at the door (docs/scenario.md, "Input files"): every class of bad input file
// or value ends `gnc launch` with exit 2 and one line naming file, line and key (for a table also
// its line and column, for a catalog the field) before any node process starts. The node
// executables come from GNC_BIN_DIR, a folder of stand-ins that only leave a mark when started:
// no mark, no process. The same checks hold for gnc mc, gnc prepare, gnc replay and a node
// executable given the file directly; output folders gnc did not write are refused untouched.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "cli_run.hpp"
#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "gnc/feedback_law/catalog.hpp"

namespace fs = std::filesystem;
using gnc_test::Result;
using gnc_test::run;

namespace {

std::string gnc() { return std::string(GNC_BIN_DIR) + "/gnc"; }

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gnc_bad_input_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "bin");
    for (const char* node : {"gnc-environment", "gnc-navigation", "gnc-trajectory-update", "gnc-drag-tracking", "gnc-bridge"}) {
      const fs::path p = dir_ / "bin" / node;
      std::ofstream(p) << "#!/bin/sh\necho \"$0\" >> \"" << spawned().string() << "\"\nexit 1\n";
      fs::permissions(p, fs::perms::owner_all);
    }
    // The output folder of an earlier run (gnc's marker and outputs): a refused launch keeps it as it is.
    fs::create_directories(dir_ / "out");
    for (const char* f : {".gnc-output", "summary.json", "trajectory.csv"}) std::ofstream(dir_ / "out" / f) << kEarlier;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path spawned() const { return dir_ / "spawned"; }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // gnc launch ARGS (distributed) with the stand-in nodes.
  Result launch_with(const std::string& args) const {
    return run("GNC_BIN_DIR=" + (dir_ / "bin").string() + " timeout 120 " + gnc() + " launch " + args);
  }
  Result launch(const std::string& scenario) const { return launch_with(scenario + " --out " + path("out")); }

  // Exit 2, one line that contains `text`, no node started, the earlier run's folder as it was.
  void expect_refused(const Result& r, const std::string& text) const {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(spawned())) << "a node process was started";
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir_ / "out")) {
      ++files;
      EXPECT_EQ(gnc_test::slurp(e.path()), kEarlier) << e.path();
    }
    EXPECT_EQ(files, 3) << "the output folder changed";
  }

  static constexpr const char* kEarlier = "written by an earlier run\n";

  // A rocket-car catalog whose CRC is right but one number is NaN.
  std::string nan_catalog() const {
    gnc::feedback_law::Catalog c = gnc::feedback_analysis::rocket_car_catalog();
    c.references[2].data.dzdp(1, 0) = std::numeric_limits<double>::quiet_NaN();
    const std::vector<std::uint8_t> bytes = gnc::feedback_law::encode(c);
    std::ofstream(dir_ / "nan.gnccat", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return path("nan.gnccat");
  }

  fs::path dir_;
};

TEST_F(BadInput, TheStandInNodesShowWhenNodesStart) {
  // The check of the check: a good scenario does start the (stand-in) nodes.
  const Result r = launch(file("good.yaml", "transport: {timeout_s: 5}\n"));
  EXPECT_EQ(r.code, 1) << r.err;  // the stand-ins exit at once
  EXPECT_TRUE(fs::exists(spawned()));
}

TEST_F(BadInput, ScenarioThatIsNotARegularFileOrTooLarge) {
  expect_refused(launch(dir_.string()), dir_.string() + ": a directory, not a regular file");
  ASSERT_EQ(::mkfifo(path("fifo.yaml").c_str(), 0600), 0);
  expect_refused(launch(path("fifo.yaml")), path("fifo.yaml") + ": a FIFO, not a regular file");
  expect_refused(launch("/dev/zero"), "/dev/zero: a character device, not a regular file");
  const std::string big = file("big.yaml", "seed: 1\n");
  fs::resize_file(big, 31u * 1024u * 1024u);
  expect_refused(launch(big), big + ": 31.0 MiB, larger than the 1 MiB a scenario file may have");
}

TEST_F(BadInput, PhysicallyMeaninglessValues) {
  const std::string rate = file("rate.yaml", "simulation:\n  rate_hz: 1e9\n");
  expect_refused(launch(rate), rate + ":2:12: simulation.rate_hz: must be > 0 and <= 1000, got 1e9");
  const std::string mass = file("mass.yaml", "vehicle:\n  mass_kg: 1e300\n");
  expect_refused(launch(mass), mass + ":2:12: vehicle.mass_kg: must be > 0 and <= 100000, got 1e300");
}

TEST_F(BadInput, TablesThatAreInvalidOrDoNotCoverTheFlight) {
  file("atm3m.csv", "altitude_m,density_kgm3,sound_speed_mps\n0,0.02,240\n1,0.019,240\n2,0.018,240\n3,0.017,240\n");
  const std::string short_table = file("short.yaml", "atmosphere:\n  table: atm3m.csv\n");
  expect_refused(launch(short_table), short_table + ":2:10: atmosphere.table: " + path("atm3m.csv") +
                                          ": column altitude_m covers 0 .. 3 m, the flight needs 5000 m");
  file("aero.csv", "mach,cd,cl\n0.5,1.0,0.1\n5,1.6,0.3\n10,nan,0.3\n40,1.6,0.3\n");
  const std::string aero = file("aero.yaml", "aerodynamics:\n  table: aero.csv\n");
  expect_refused(launch(aero), aero + ":2:10: aerodynamics.table: " + path("aero.csv") +
                                   ":4: column cd: must be a finite number, got 'nan'");
  file("wind.csv", "altitude_m,north_mps,east_mps\n0,0,0\n200000,0,0\n100000,0,0\n");
  const std::string wind = file("wind.yaml", "wind:\n  model: table\n  table: wind.csv\n");
  expect_refused(launch(wind), wind + ":3:10: wind.table: " + path("wind.csv") +
                                   ":4: column altitude_m: must increase strictly, got 100000 after 200000");
}

TEST_F(BadInput, CatalogWithARightCrcButANaN) {
  const std::string catalog = nan_catalog();
  const std::string s = file("nan.yaml", "guidance:\n  trajectory_update:\n    mode: sensitivity\n    catalog: nan.gnccat\n");
  expect_refused(launch(s), s + ":4:14: guidance.trajectory_update.catalog: " + catalog +
                                ": catalog with a number that is not finite: references[2].dzdp(1, 0): not a finite number");
  // A corrupted byte: the CRC tells.
  std::string bytes = gnc_test::slurp(catalog);
  bytes[bytes.size() / 2] ^= 0x10;
  std::ofstream(path("crc.gnccat"), std::ios::binary) << bytes;
  const std::string crc = file("crc.yaml", "guidance:\n  trajectory_update:\n    mode: sensitivity\n    catalog: crc.gnccat\n");
  expect_refused(launch(crc), crc + ":4:14: guidance.trajectory_update.catalog: " + path("crc.gnccat") +
                                  ": catalog corrupted (CRC-32 mismatch)");
  const std::string fifo = path("fifo.gnccat");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string f = file("fifo.yaml", "guidance:\n  trajectory_update:\n    mode: sensitivity\n    catalog: fifo.gnccat\n");
  expect_refused(launch(f), f + ":4:14: guidance.trajectory_update.catalog: " + fifo + ": a FIFO, not a regular file");
  // A sound catalog of another problem (the rocket car) does not fit the entry problem.
  const std::vector<std::uint8_t> car = gnc::feedback_law::encode(gnc::feedback_analysis::rocket_car_catalog());
  std::ofstream(path("car.gnccat"), std::ios::binary)
      .write(reinterpret_cast<const char*>(car.data()), static_cast<std::streamsize>(car.size()));
  const std::string other = file("car.yaml", "guidance:\n  trajectory_update:\n    mode: sensitivity\n    catalog: car.gnccat\n");
  expect_refused(launch(other), other + ":4:14: guidance.trajectory_update.catalog: " + path("car.gnccat") +
                                    ": the catalog does not fit the entry problem");
  // gnc mc makes the same check before its first run.
  const Result mc = run("timeout 120 " + gnc() + " mc " + s + " --cases 1 --no-plots --out " + path("mc"));
  EXPECT_EQ(mc.code, 2) << mc.err;
  EXPECT_NE(mc.err.find(s + ":4:14: guidance.trajectory_update.catalog: " + catalog + ": catalog with a number that is not finite"),
            std::string::npos) << mc.err;
  EXPECT_FALSE(fs::exists(dir_ / "mc"));
}

TEST_F(BadInput, OutputFolderGncDidNotWriteIsRefusedUntouched) {
  const std::string good = file("good.yaml", "transport: {timeout_s: 5}\n");
  fs::create_directories(dir_ / "mine");
  file("mine/summary.json", "my own file\n");
  const Result r = launch_with(good + " --out " + path("mine"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out " + path("mine") + ": holds files gnc did not write"), std::string::npos) << r.err;
  EXPECT_EQ(gnc_test::slurp(dir_ / "mine" / "summary.json"), "my own file\n");
  EXPECT_FALSE(fs::exists(spawned()));
  // output.dir of the scenario: reported at the key.
  const std::string keyed = file("keyed.yaml", "output:\n  dir: " + path("mine") + "\n");
  const Result k = launch_with(keyed);
  EXPECT_EQ(k.code, 2) << k.err;
  EXPECT_NE(k.err.find(keyed + ":2:8: output.dir: " + path("mine") + ": holds files gnc did not write"), std::string::npos)
      << k.err;
  // A record file outside gnc's folders is not replaced either.
  const std::string record = file("mine.mcap", "my recording\n");
  const Result rec = launch_with(good + " --out " + path("fresh") + " --record " + record);
  EXPECT_EQ(rec.code, 2) << rec.err;
  EXPECT_EQ(gnc_test::slurp(record), "my recording\n");
  // A new folder gets the marker; gnc may write into it again, and into an empty folder.
  EXPECT_EQ(launch_with(good + " --out " + path("new")).code, 1);  // the stand-ins fail the run
  EXPECT_TRUE(fs::exists(dir_ / "new" / ".gnc-output"));
  EXPECT_EQ(launch_with(good + " --out " + path("new")).code, 1);
  fs::create_directories(dir_ / "empty");
  EXPECT_EQ(launch_with(good + " --out " + path("empty")).code, 1);
  EXPECT_TRUE(fs::exists(dir_ / "empty" / ".gnc-output"));
}

TEST_F(BadInput, EveryEntryRefusesTheSameInput) {
  file("atm3m.csv", "altitude_m,density_kgm3,sound_speed_mps\n0,0.02,240\n1,0.019,240\n2,0.018,240\n3,0.017,240\n");
  const std::string s = file("short.yaml", "atmosphere:\n  table: atm3m.csv\n");
  const std::string where = s + ":2:10: atmosphere.table: ";
  for (const std::string& cmd : {gnc() + " mc " + s + " --cases 1 --no-plots --out " + path("mc"),
                                 gnc() + " prepare " + s + " --out " + path("c.gnccat"),
                                 std::string(GNC_BIN_DIR) + "/gnc-navigation --scenario " + s + " --domain 232 --out " +
                                     path("n")}) {
    const Result r = run("timeout 120 " + cmd);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(where), std::string::npos) << cmd << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "mc"));
  EXPECT_FALSE(fs::exists(dir_ / "c.gnccat"));
  // A recording that is no regular file, for both replay modes.
  ASSERT_EQ(::mkfifo(path("fifo.mcap").c_str(), 0600), 0);
  for (const std::string& mode : {std::string(" --rate 0"), std::string(" --drive navigation --compare")}) {
    const Result r = run("timeout 60 " + gnc() + " replay " + path("fifo.mcap") + mode);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(path("fifo.mcap") + ": a FIFO, not a regular file: refused as a recording"), std::string::npos)
        << r.err;
  }
  // gnc prepare replaces a catalog, never another file.
  const std::string notes = file("notes.txt", "keep me\n");
  const Result p = run(gnc() + " prepare " + file("ok.yaml", "") + " --out " + notes);
  EXPECT_EQ(p.code, 2) << p.err;
  EXPECT_EQ(gnc_test::slurp(notes), "keep me\n");
}

}  // namespace
