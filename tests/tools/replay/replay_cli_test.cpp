// `gnc replay` end to end: --drive --compare exit codes and report (in process and with the
// node executable over DDS), timed replay received by a DdsBus subscriber (every sample, and the
// rate respected), lockstep replay into a live gnc-navigation process, and truncated or corrupt
// files rejected with a clear message before anything is published.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "../../runtime/recorder/cli_util.hpp"
#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/domain_lease.hpp"
#include "gnc/replay/recording.hpp"
#include "replay_test_util.hpp"

namespace {

using gnc_test::run;
using gnc_test::TempDir;

class ReplayCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    gnc_test::record_in_process("mpl_nominal", {}, file());
    counts_ = new std::map<gnc::msg::Topic, long>;
    for (const auto& m : gnc::replay::load_recording(file()).messages) ++(*counts_)[m.topic];
  }
  static void TearDownTestSuite() {
    delete counts_;
    delete dir_;
  }
  static std::string file() { return dir_->file("nominal.mcap"); }
  static TempDir* dir_;
  static std::map<gnc::msg::Topic, long>* counts_;
};

TempDir* ReplayCli::dir_ = nullptr;
std::map<gnc::msg::Topic, long>* ReplayCli::counts_ = nullptr;

TEST_F(ReplayCli, DriveUnchangedNodeExitsZero) {
  const auto c = run({gnc_test::gnc_bin(), "replay", file(), "--drive", "drag-tracking", "--compare"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("identical"), std::string::npos) << c.out;
}

TEST_F(ReplayCli, DriveChangedGainExitsOneWithTheFirstTick) {
  const auto in = run({gnc_test::gnc_bin(), "replay", file(), "--drive", "drag-tracking", "--compare", "--set",
                       "guidance.tracking.parameters.damping=0.9"});
  EXPECT_EQ(in.code, 1) << in.out << in.err;
  const auto at = in.out.find("first differing tick ");
  ASSERT_NE(at, std::string::npos) << in.out;
  EXPECT_NE(in.out.find("gnc/bank_command.bank_cmd_rad"), std::string::npos) << in.out;
  // The node executable over DDS gives the same report.
  const auto dds = run({gnc_test::gnc_bin(), "replay", file(), "--drive", "drag-tracking", "--compare", "--set",
                        "guidance.tracking.parameters.damping=0.9", "--transport", "dds"});
  EXPECT_EQ(dds.code, 1) << dds.out << dds.err;
  const auto report = [](const std::string& out) { return out.substr(out.find("compared")); };
  EXPECT_EQ(report(dds.out), report(in.out));
}

TEST_F(ReplayCli, DriveNavigationOverDdsIsIdentical) {
  const auto c = run({gnc_test::gnc_bin(), "replay", file(), "--drive", "navigation", "--compare", "--transport", "dds"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("gnc/nav_estimate " + std::to_string(counts_->at(gnc::msg::Topic::NavEstimate))),
            std::string::npos)
      << c.out;
}

TEST_F(ReplayCli, DriveBadUsage) {
  EXPECT_EQ(run({gnc_test::gnc_bin(), "replay", file(), "--drive", "environment", "--compare"}).code, 2);
  EXPECT_EQ(run({gnc_test::gnc_bin(), "replay", file(), "--drive", "navigation"}).code, 2);
  const auto bad = run({gnc_test::gnc_bin(), "replay", file(), "--drive", "navigation", "--compare", "--set",
                        "navigation.ekf.process_nois=1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("process_nois"), std::string::npos) << bad.err;
}

TEST_F(ReplayCli, TimedReplayDeliversEverySampleAtTheRate) {
  gnc::dds::DomainLease lease = gnc::dds::DomainLease::acquire();
  gnc::dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  std::map<gnc::msg::Topic, long> got;
  {
    gnc::dds::DdsBus bus(cfg, "replay-test-subscriber");
    for (auto t : {gnc::msg::Topic::Tick, gnc::msg::Topic::BankCommand})
      bus.subscribe(t, [&got](const gnc::msg::Message& m) { ++got[gnc::msg::topic_of(m)]; });
    const int pid = gnc_test::spawn({gnc_test::gnc_bin(), "replay", file(), "--domain", std::to_string(cfg.domain_id),
                                     "--topics", "gnc/tick", "gnc/bank_command", "--rate", "2", "--wait-subscribers", "1"},
                                    dir_->file("timed.out"), dir_->file("timed.err"));
    int code = -3;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < end) {
      bus.poll(0.01);
      int st = 0;
      if (code == -3 && ::waitpid(pid, &st, WNOHANG) == pid) code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      if (code != -3 && got[gnc::msg::Topic::Tick] == counts_->at(gnc::msg::Topic::Tick) &&
          got[gnc::msg::Topic::BankCommand] == counts_->at(gnc::msg::Topic::BankCommand))
        break;
    }
    EXPECT_EQ(code, 0) << gnc_test::slurp(dir_->file("timed.err"));
  }
  EXPECT_EQ(got[gnc::msg::Topic::Tick], counts_->at(gnc::msg::Topic::Tick));
  EXPECT_EQ(got[gnc::msg::Topic::BankCommand], counts_->at(gnc::msg::Topic::BankCommand));
  // The recording spans the in-process run's wall time; at rate 2 the replay takes half of it.
  const auto rec = gnc::replay::load_recording(file(), {gnc::msg::Topic::Tick, gnc::msg::Topic::BankCommand});
  const double span_s = (rec.messages.back().log_time_ns - rec.messages.front().log_time_ns) * 1e-9;
  const std::string out = gnc_test::slurp(dir_->file("timed.out"));
  const double wall_s = std::stod(out.substr(out.find(" in ") + 4));
  EXPECT_GE(wall_s, 0.95 * span_s / 2) << out;
}

// Secured: the live node and the replay's stand-ins join with identities of one lasting keystore
// (the stand-in of each node as that node, docs/security.md).
TEST_F(ReplayCli, LockstepIntoLiveNavigationProcess) {
  gnc::dds::DomainLease lease = gnc::dds::DomainLease::acquire();
  const std::string domain = std::to_string(lease.domain_id());
  const std::string keys = dir_->file("keys");
  ASSERT_EQ(run({gnc_test::gnc_bin(), "security", "init", keys}).code, 0);
  const int nav = gnc_test::spawn({std::string(GNC_BIN_DIR) + "/gnc-navigation", "--scenario",
                                   gnc_test::scenario_file("mpl_nominal"), "--domain", domain, "--out", dir_->path(),
                                   "--keystore", keys},
                                  dir_->file("nav.out"), dir_->file("nav.err"));
  const auto c = run({gnc_test::gnc_bin(), "replay", file(), "--lockstep", "--domain", domain, "--keystore", keys,
                      "--topics", "gnc/tick", "gnc/truth_state", "gnc/imu", "gnc/reference_trajectory",
                      "gnc/bank_command", "gnc/node_status", "gnc/run_result"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  EXPECT_EQ(gnc_test::wait_exit(nav, 30.0), 0) << gnc_test::slurp(dir_->file("nav.err"));
  // Every NavEstimate plus the Ready status came back from the live node.
  const long expected = counts_->at(gnc::msg::Topic::NavEstimate) + 1;
  EXPECT_NE(c.out.find("live: navigation (" + std::to_string(expected) + " samples"), std::string::npos) << c.out;
}

TEST_F(ReplayCli, LockstepWithoutTheClockIsRefused) {
  const auto c = run({gnc_test::gnc_bin(), "replay", file(), "--lockstep", "--topics", "gnc/bank_command"});
  EXPECT_EQ(c.code, 2) << c.err;
  EXPECT_NE(c.err.find("owns the clock"), std::string::npos) << c.err;
}

TEST_F(ReplayCli, TruncatedAndCorruptFilesFailClearly) {
  const std::vector<char> bytes = [] {
    std::ifstream f(file(), std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(f), {});
  }();
  const std::string truncated = dir_->file("truncated.mcap"), flipped = dir_->file("flipped.mcap");
  std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  std::vector<char> f = bytes;
  f[f.size() / 3] ^= 0x40;
  std::ofstream(flipped, std::ios::binary).write(f.data(), static_cast<std::streamsize>(f.size()));
  for (const std::string& bad : {truncated, flipped}) {
    const auto c = run({gnc_test::gnc_bin(), "replay", bad, "--rate", "0"});
    EXPECT_EQ(c.code, 2) << bad << c.err;
    EXPECT_NE(c.err.find(bad + ": offset "), std::string::npos) << c.err;
    EXPECT_EQ(c.err.find("published"), std::string::npos);
    const auto d = run({gnc_test::gnc_bin(), "replay", bad, "--drive", "navigation", "--compare"});
    EXPECT_EQ(d.code, 2) << bad << d.err;
    EXPECT_NE(d.err.find(bad + ": offset "), std::string::npos) << d.err;
  }
  const auto missing = run({gnc_test::gnc_bin(), "replay", dir_->file("none.mcap")});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("none.mcap"), std::string::npos) << missing.err;
}

}  // namespace
