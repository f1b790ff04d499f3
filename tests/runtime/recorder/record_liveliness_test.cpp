// A recorder never holds the run it records: a `gnc record` that dies (SIGKILL) or stalls
// (SIGSTOP) in the middle of a run is dropped by the run's writers within its liveliness lease
// (RecorderOptions::lease_s), so they stop keeping samples for it and stop waiting for its
// acknowledgements, as a node's DdsBus does before it ends. Without the short lease the writer
// would wait for Fast DDS's default of 20 s, longer than the bound below.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli_util.hpp"
#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/domain_lease.hpp"

using namespace gnc;
using namespace gnc_test;

namespace {

// Below Fast DDS's default lease (20 s), well above the recorder's (2 s).
constexpr double kDropBound_s = 10.0;

class DeadRecorder : public ::testing::TestWithParam<int> {};

TEST_P(DeadRecorder, DoesNotHoldTheRunsWriters) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  const std::string dir = fresh_dir("dead_recorder_" + std::to_string(GetParam()));
  const int pid = spawn({gnc_bin(), "record", "--domain", std::to_string(lease.domain_id()), "--topics", "gnc/tick",
                         "--out", dir + "/r.mcap"},
                        dir + "/out.txt", dir + "/err.txt");
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  {
    dds::DdsBus run(cfg, "test-run");  // the writer side of a node
    run.advertise(msg::Topic::Tick);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (run.matched_readers(msg::Topic::Tick) < 1 && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(run.matched_readers(msg::Topic::Tick), 1) << slurp(dir + "/err.txt");
    for (uint32_t k = 0; k < 100; ++k) run.publish(msg::Tick{k});
    ASSERT_TRUE(run.flush(30.0));  // a live recorder acknowledges everything
    ASSERT_EQ(::kill(pid, GetParam()), 0);
    for (uint32_t k = 100; k < 200; ++k) run.publish(msg::Tick{k});
    // What the writer reports: every sample acknowledged by the readers it still has, and the
    // dead or stopped recorder no longer among them.
    EXPECT_TRUE(run.flush(kDropBound_s));
    // The unmatch is reported by a listener, which may run just after the flush returned.
    const auto unmatch_end = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (run.matched_readers(msg::Topic::Tick) > 0 && std::chrono::steady_clock::now() < unmatch_end)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(run.matched_readers(msg::Topic::Tick), 0);
  }  // the bus's destructor (a node's end) does not wait either
  ::kill(pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
}

// A whole distributed run (mpl_nominal, four node processes) on a fixed domain, once alone and
// once with a `gnc record` on its domain that is SIGSTOPped as soon as it has matched the run's
// writers: the stopped recorder must not delay the run's end by more than its lease and some
// margin (without the short lease each node's final flush would wait for it up to Fast DDS's
// 20 s lease, beyond the bound).
double launch_seconds(const std::string& scenario_file, const std::string& out, int* code) {
  const auto t0 = std::chrono::steady_clock::now();
  const Command c = run({gnc_bin(), "launch", scenario_file, "--out", out});
  *code = c.code;
  if (c.code != 0) ADD_FAILURE() << c.out << c.err;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(StoppedRecorder, DoesNotDelayTheEndOfTheRunItRecords) {
  constexpr double kDelayBound_s = 8.0;
  const std::string dir = fresh_dir("stopped_recorder");
  dds::DomainLease lease = dds::DomainLease::acquire();
  const int domain = lease.domain_id();
  lease.release();  // the launch leases it itself (the recorder does not)
  const std::string file =
      scenario_with("mpl_nominal.yaml", dir, "domain_id: auto", "domain_id: " + std::to_string(domain));
  ASSERT_FALSE(file.empty());
  int code = -1;
  const double alone_s = launch_seconds(file, dir + "/alone", &code);
  ASSERT_EQ(code, 0);

  const int rec = spawn({gnc_bin(), "record", "--domain", std::to_string(domain), "--out", dir + "/r.mcap",
                         "--progress-s", "0.05"},
                        dir + "/rec_out.txt", dir + "/rec_err.txt");
  std::atomic<bool> ended{false};
  std::thread stopper([&] {
    // Stop it once it has matched writers of the run (their samples are then kept for it).
    while (!ended) {
      const std::string err = slurp(dir + "/rec_err.txt");
      const auto m = err.rfind(" writers matched");
      const auto from = m == std::string::npos ? m : err.rfind(' ', m - 1);
      if (from != std::string::npos && std::atoi(err.c_str() + from + 1) >= 4) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(rec, SIGSTOP);
  });
  const double stopped_s = launch_seconds(file, dir + "/stopped", &code);
  ended = true;
  stopper.join();
  ::kill(rec, SIGKILL);
  ::kill(rec, SIGCONT);
  int st = 0;
  ::waitpid(rec, &st, 0);
  EXPECT_EQ(code, 0);
  EXPECT_NE(slurp(dir + "/rec_err.txt").find(" writers matched"), std::string::npos) << slurp(dir + "/rec_err.txt");
  std::cout << "run alone " << alone_s << " s, with a stopped recorder " << stopped_s << " s\n";
  EXPECT_LT(stopped_s, alone_s + kDelayBound_s);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, DeadRecorder, ::testing::Values(SIGKILL, SIGSTOP),
                         [](const auto& info) { return std::string(info.param == SIGKILL ? "Killed" : "Stopped"); });

}  // namespace
