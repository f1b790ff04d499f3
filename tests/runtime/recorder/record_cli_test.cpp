// `gnc record` standalone: started on a private (leased) domain, it records the N samples a
// DdsBus of the test publishes; SIGINT ends it and the file is finalised (renamed, indexed,
// readable by both readers) with exactly N messages. Bad usage exits 2.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "cli_util.hpp"
#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/domain_lease.hpp"

namespace fs = std::filesystem;
using namespace gnc;
using namespace gnc_test;

TEST(GncRecord, SigintFinalisesTheFileWithEverySample) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  const std::string dir = fresh_dir("record_cli");
  const std::string file = dir + "/nav.mcap";
  const int pid = spawn({gnc_bin(), "record", "--domain", std::to_string(lease.domain_id()), "--topics", "gnc/nav_estimate",
                         "--regex", "^gnc/tick$", "--out", file, "--compression", "lz4"},
                        dir + "/out.txt", dir + "/err.txt");
  constexpr uint32_t kN = 120;
  {
    dds::DdsConfig cfg;
    cfg.domain_id = lease.domain_id();
    dds::DdsBus pub(cfg, "test-publisher");
    pub.advertise(msg::Topic::NavEstimate);
    pub.advertise(msg::Topic::ImuSample);  // not selected
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (pub.matched_readers(msg::Topic::NavEstimate) < 1 && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(pub.matched_readers(msg::Topic::NavEstimate), 1) << slurp(dir + "/err.txt");
    EXPECT_EQ(pub.matched_readers(msg::Topic::ImuSample), 0);
    for (uint32_t k = 0; k < kN; ++k) {
      msg::NavEstimate n;
      n.tick = k;
      n.altitude_m = 1000.0 * k;
      pub.publish(n);
      pub.publish(msg::ImuSample{k});
    }
    ASSERT_TRUE(pub.flush(20.0));  // every sample acknowledged by the recorder's reader
  }
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid, 30.0), 0) << slurp(dir + "/err.txt");
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  const Counts expected = {{"gnc/nav_estimate", kN}, {"gnc/tick", 0}};
  EXPECT_EQ(read_counts_cpp(file), expected);
  EXPECT_EQ(read_counts_js(file), expected);
  const std::string out = slurp(dir + "/out.txt");
  EXPECT_NE(out.find("recorded 120 messages to " + file), std::string::npos) << out;
  EXPECT_NE(out.find("gnc/tick 0, gnc/nav_estimate 120"), std::string::npos) << out;
  fs::remove_all(dir);
}

TEST(GncRecord, BadUsageExits2) {
  const std::string dir = fresh_dir("record_usage");
  const Command unknown = run({gnc_bin(), "record", "--domain", "150", "--topics", "gnc/nope", "--out", dir + "/x.mcap"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown topic 'gnc/nope'"), std::string::npos) << unknown.err;
  const Command domain = run({gnc_bin(), "record", "--domain", "999", "--out", dir + "/x.mcap"});
  EXPECT_EQ(domain.code, 2) << domain.err;
  const Command codec = run({gnc_bin(), "record", "--domain", "150", "--out", dir + "/x.mcap", "--compression", "gzip"});
  EXPECT_EQ(codec.code, 2) << codec.err;
  EXPECT_FALSE(fs::exists(dir + "/x.mcap.tmp"));
  fs::remove_all(dir);
}

TEST(GncRecord, SigtermWithNoPublisherGivesAFinalisedEmptyRecording) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  const std::string dir = fresh_dir("record_sigterm");
  const std::string file = dir + "/empty.mcap";
  const int pid = spawn({gnc_bin(), "record", "--domain", std::to_string(lease.domain_id()), "--out", file},
                        dir + "/out.txt", dir + "/err.txt");
  // The recorder announces itself on stderr once its readers exist.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (slurp(dir + "/err.txt").find("recording 8 topics") == std::string::npos && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(file + ".tmp"));  // written under the temporary name until finalised
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  ASSERT_EQ(wait_exit(pid, 30.0), 0) << slurp(dir + "/err.txt");
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  const Counts c = read_counts_cpp(file);
  EXPECT_EQ(c.size(), 8u);  // every channel, even silent
  for (const auto& [topic, n] : c) EXPECT_EQ(n, 0) << topic;
  EXPECT_NE(slurp(dir + "/out.txt").find("(stopped by Terminated)"), std::string::npos) << slurp(dir + "/out.txt");
  fs::remove_all(dir);
}
