// `gnc launch --record`: a distributed run of the nominal scenario recorded by the launcher's
// recorder, and the same scenario in process; both files read back with gnc::mcap::Reader and
// with @mcap/core, and the per-topic counts are what the run produced. With R = rows of
// trajectory.csv (lines minus the header), observed and explained by EnvironmentNode:
//   gnc/truth_state = gnc/imu = R: each logged tick k was announced by publish_tick() (truth,
//                     IMU, Tick k), the row being logged once navigation and tracking answered;
//   gnc/nav_estimate = gnc/bank_command = R: one answer per tick from each;
//   gnc/tick        = R + 1: the R non-final Ticks plus the final Tick that finish() publishes
//                     after the last row (it announces no new state);
//   gnc/reference_trajectory = 1 (mode fixed: the nominal reference only);
//   gnc/run_result  = 1;
//   gnc/node_status = 4 + (R - 1) / 100: one Ready per node, plus the trajectory node's
//                     Running acknowledgement of each update slot k > 0, k % 100 == 0 (period
//                     10 s at 10 Hz) among the logged ticks 0 .. R - 1 (27 for mpl_nominal).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using namespace gnc_test;

namespace {

long csv_rows(const std::string& path) {
  std::istringstream in(slurp(path));
  long lines = 0;
  for (std::string l; std::getline(in, l);) lines += l.empty() ? 0 : 1;
  return lines - 1;  // header
}

// The counts a recording of a run with `rows` logged ticks must hold (see the file comment).
void expect_run_counts(const Counts& c, long rows) {
  EXPECT_EQ(c.size(), 8u);
  EXPECT_EQ(c.at("gnc/tick"), rows + 1);
  for (const char* t : {"gnc/truth_state", "gnc/imu", "gnc/nav_estimate", "gnc/bank_command"})
    EXPECT_EQ(c.at(t), rows) << t;
  EXPECT_EQ(c.at("gnc/reference_trajectory"), 1);
  EXPECT_EQ(c.at("gnc/run_result"), 1);
  EXPECT_EQ(c.at("gnc/node_status"), 4 + (rows - 1) / 100);
}

}  // namespace

TEST(LaunchRecord, DistributedAndInProcessRecordTheSameMessages) {
  const std::string dir = fresh_dir("launch_record");
  const Command dist = run({gnc_bin(), "launch", scenario("mpl_nominal.yaml"), "--out", dir + "/dds", "--record",
                            dir + "/dds.mcap"});
  ASSERT_EQ(dist.code, 0) << dist.err;
  EXPECT_NE(dist.out.find("recording  " + dir + "/dds.mcap"), std::string::npos) << dist.out;
  EXPECT_FALSE(fs::exists(dir + "/dds.mcap.tmp"));
  const long rows = csv_rows(dir + "/dds/trajectory.csv");
  ASSERT_GT(rows, 100);
  const Counts dds_cpp = read_counts_cpp(dir + "/dds.mcap");
  EXPECT_EQ(read_counts_js(dir + "/dds.mcap"), dds_cpp);
  expect_run_counts(dds_cpp, rows);

  const Command inproc = run({gnc_bin(), "launch", scenario("mpl_nominal.yaml"), "--in-process", "--out", dir + "/ip",
                              "--record", dir + "/ip.mcap"});
  ASSERT_EQ(inproc.code, 0) << inproc.err;
  EXPECT_EQ(csv_rows(dir + "/ip/trajectory.csv"), rows);
  const Counts ip_cpp = read_counts_cpp(dir + "/ip.mcap");
  EXPECT_EQ(read_counts_js(dir + "/ip.mcap"), ip_cpp);
  EXPECT_EQ(ip_cpp, dds_cpp);
  std::cout << "per-topic counts:";
  for (const auto& [t, n] : dds_cpp) std::cout << " " << t << " " << n;
  std::cout << "\n";
  fs::remove_all(dir);
}

TEST(LaunchRecord, ScenarioOutputRecordIsRelativeToTheOutputFolder) {
  const std::string dir = fresh_dir("launch_record_key");
  const std::string yaml = dir + "/s.yaml";
  std::string text = slurp(scenario("mpl_nominal.yaml"));
  text += "\n";
  // output.record is set by appending to the output section (the last one of the file).
  const auto pos = text.find("output:\n");
  ASSERT_NE(pos, std::string::npos);
  text.insert(pos + 8, "  record: run.mcap\n");
  { std::ofstream(yaml) << text; }
  const Command r = run({gnc_bin(), "launch", yaml, "--in-process", "--out", dir + "/o"});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir + "/o/run.mcap")) << r.out;
  expect_run_counts(read_counts_cpp(dir + "/o/run.mcap"), csv_rows(dir + "/o/trajectory.csv"));
  fs::remove_all(dir);
}

// A node killed in the middle of the run: the launch fails, and the recording of what was
// flown is still finalised and names the failure on stderr.
TEST(LaunchRecord, FailedRunStillFinalisesTheRecording) {
  const std::string dir = fresh_dir("launch_record_fail");
  ::setenv("GNC_FAULT", "kill:navigation@300", 1);
  const Command r = run({gnc_bin(), "launch", scenario("mpl_nominal.yaml"), "--out", dir + "/o", "--record",
                         dir + "/fail.mcap"});
  ::unsetenv("GNC_FAULT");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("recording  " + dir + "/fail.mcap"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/fail.mcap.tmp"));
  const Counts c = read_counts_cpp(dir + "/fail.mcap");
  EXPECT_GT(c.at("gnc/tick"), 10);
  EXPECT_LT(c.at("gnc/tick"), 2336);
  EXPECT_EQ(c.at("gnc/run_result"), 0);
  fs::remove_all(dir);
}
