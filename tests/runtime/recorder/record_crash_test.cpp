// Recordings survive a crash: the recorder closes a chunk at the latest `chunk.seconds` after
// its first record, so SIGKILL loses at most that much, and `gnc bag recover` keeps the rest,
// metadata included.
// - `gnc record --chunk-s 0.25` killed while a DdsBus publishes: every tick the recorder had
//   acknowledged well before the kill is in the recovered file;
// - `gnc launch --record` (distributed, default 1 s) killed in the middle of the nominal run:
//   the recovered file is a prefix, message for message, of the same run recorded in process
//   (runs are deterministic), holds the scenario metadata, and reaches to within the last
//   second before the kill; the orphaned nodes end by themselves.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <map>
#include <thread>

#include "cli_util.hpp"
#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/domain_lease.hpp"
#include "gnc/dds/topic_types.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"

namespace fs = std::filesystem;
using namespace gnc;
using namespace gnc_test;

namespace {

using Clock = std::chrono::steady_clock;

// Payloads per topic in log-time order, and the latest log time.
struct Recording {
  std::map<std::string, std::vector<std::vector<uint8_t>>> payloads;
  uint64_t last_log_ns = 0;
};

// Payloads in their canonical serialization: the bytes a DDS reader receives may carry the
// padding to 4 bytes that the RTPS submessage adds after the CDR body.
Recording read_recording(const std::string& file) {
  mcap::Reader r(file);
  r.verify();
  Recording rec;
  mcap::MessageStream s = r.messages();
  mcap::Message m;
  std::map<std::string, msg::Topic> types;
  for (int i = 0; i < msg::kTopicCount; ++i) types[msg::topic_name(static_cast<msg::Topic>(i))] = static_cast<msg::Topic>(i);
  while (s.next(m)) {
    const std::string& topic = r.channels().at(m.channel_id).topic;
    rec.payloads[topic].push_back(dds::serialize(dds::deserialize(types.at(topic), m.data)));
    rec.last_log_ns = std::max(rec.last_log_ns, m.log_time);
  }
  return rec;
}

uint64_t system_now_ns() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

// SIGKILL to every child process of this one (found in /proc).
void kill_children() {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string stat = slurp(e.path().string() + "/stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    int ppid = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %*c %d", &ppid) == 1 && ppid == ::getpid())
      ::kill(std::stoi(e.path().filename().string()), SIGKILL);
  }
}

std::string report(const mcap::RecoverResult& r) {
  std::string s = "recovered " + std::to_string(r.messages) + "\n";
  for (const std::string& l : r.dropped) s += "dropped: " + l + "\n";
  return s + "stop: " + r.stop_reason;
}

// Only the partial record a kill cuts off at the end may be dropped.
void expect_nothing_but_the_tail_dropped(const mcap::RecoverResult& r) {
  EXPECT_LE(r.dropped.size(), 1u) << report(r);
  for (const std::string& l : r.dropped) EXPECT_NE(l.find("runs past the end of the file"), std::string::npos) << report(r);
  EXPECT_EQ(r.chunks_dropped, 0u) << report(r);
}

TEST(RecordCrash, SigkillOfGncRecordKeepsWhatItAcknowledgedBeforeTheLastChunkAge) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  const std::string dir = fresh_dir("record_kill");
  const std::string file = dir + "/k.mcap";
  constexpr double kChunk_s = 0.25;
  const int pid = spawn({gnc_bin(), "record", "--domain", std::to_string(lease.domain_id()), "--topics", "gnc/tick",
                         "--out", file, "--chunk-s", std::to_string(kChunk_s), "--progress-s", "0.1"},
                        dir + "/out.txt", dir + "/err.txt");
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  uint32_t acknowledged = 0;  // ticks 0 .. acknowledged - 1 reached the recorder
  {
    dds::DdsBus run(cfg, "test-run");
    run.advertise(msg::Topic::Tick);
    const auto match_end = Clock::now() + std::chrono::seconds(30);
    while (run.matched_readers(msg::Topic::Tick) < 1 && Clock::now() < match_end)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(run.matched_readers(msg::Topic::Tick), 1) << slurp(dir + "/err.txt");
    // Both sides of the match (the recorder's reader says so in its progress lines).
    while (slurp(dir + "/err.txt").find(" 1 writers matched") == std::string::npos && Clock::now() < match_end)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_NE(slurp(dir + "/err.txt").find(" 1 writers matched"), std::string::npos) << slurp(dir + "/err.txt");
    uint32_t k = 0;
    auto publish_for = [&](double s) {
      for (const auto end = Clock::now() + std::chrono::duration<double>(s); Clock::now() < end; ++k) {
        run.publish(msg::Tick{k, 0.01 * k});
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    };
    publish_for(1.0);
    ASSERT_TRUE(run.flush(30.0));
    acknowledged = k;
    publish_for(kChunk_s + 0.75);  // the chunk age, and time for the writing thread to run
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    publish_for(0.2);
  }
  EXPECT_EQ(wait_exit(pid, 30.0), -1);
  ASSERT_TRUE(fs::exists(file + ".tmp"));
  const mcap::RecoverResult r = mcap::recover(file + ".tmp", file);
  expect_nothing_but_the_tail_dropped(r);
  const Recording rec = read_recording(file);
  const auto& ticks = rec.payloads.at("gnc/tick");
  ASSERT_GE(ticks.size(), acknowledged) << report(r);
  for (uint32_t i = 0; i < ticks.size(); ++i)  // every tick, in order, none missing
    ASSERT_EQ(std::get<msg::Tick>(dds::deserialize(msg::Topic::Tick, ticks[i])).tick_number, i);
  fs::remove_all(dir);
}

TEST(RecordCrash, SigkillOfTheRecordingLauncherLosesAtMostTheLastSecond) {
  const std::string dir = fresh_dir("launch_kill");
  // Paced at 40 simulated seconds per wall-clock second (about 6 s for the 233 s flight), so
  // that the kill below falls inside the run on a fast, idle machine too.
  const std::string paced = scenario_with("mpl_nominal.yaml", dir, "realtime_factor: 0", "realtime_factor: 40");
  ASSERT_FALSE(paced.empty());
  const Command ref = run({gnc_bin(), "launch", paced, "--in-process", "--out", dir + "/ip",
                           "--record", dir + "/ref.mcap"});
  ASSERT_EQ(ref.code, 0) << ref.err;
  const Recording reference = read_recording(dir + "/ref.mcap");

  // The launcher's nodes outlive it briefly (SIGTERM on its death): reap them here.
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const std::string file = dir + "/run.mcap";
  const int pid = spawn({gnc_bin(), "launch", paced, "--out", dir + "/o", "--record", file},
                        dir + "/out.txt", dir + "/err.txt");
  // The header, schemas, channels and metadata come first, then chunks, closed by age (the run
  // makes far fewer messages a second than a chunk's message limit). Each time the file grows,
  // a chunk has just been closed: once one with ticks is in (the start-up, slow on a loaded
  // machine, is over), kill 1.6 chunk periods later, so that the open chunk is about 0.6 s old.
  uintmax_t size = 0;
  bool ticking = false;
  for (const auto end = Clock::now() + std::chrono::seconds(120); !ticking && Clock::now() < end;) {
    std::error_code ec;
    const uintmax_t now = fs::file_size(file + ".tmp", ec);
    if (!ec && now != size) {
      size = now;
      const std::string bytes = slurp(file + ".tmp");
      mcap::recover("partial", std::vector<uint8_t>(bytes.begin(), bytes.end()), dir + "/partial.mcap");
      ticking = read_recording(dir + "/partial.mcap").payloads.count("gnc/tick") > 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(ticking) << slurp(dir + "/err.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(1600));
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, WNOHANG), 0) << "the run ended before the kill; " << slurp(dir + "/out.txt");
  const uint64_t kill_ns = system_now_ns();
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_EQ(::waitpid(pid, &st, 0), pid);
  // The orphaned nodes end by themselves (bounded: a stuck one is killed and fails the test).
  int orphans = 0;
  for (const auto end = Clock::now() + std::chrono::seconds(60);;) {
    const pid_t child = ::waitpid(-1, &st, WNOHANG);
    if (child > 0) {
      ++orphans;
      continue;
    }
    if (child < 0) break;  // none left
    if (Clock::now() > end) {
      ADD_FAILURE() << "a node of the killed launch did not end";
      kill_children();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  EXPECT_EQ(orphans, 4);

  const mcap::RecoverResult r = mcap::recover(file + ".tmp", file);
  expect_nothing_but_the_tail_dropped(r);
  EXPECT_TRUE(r.unverified.empty());
  // The scenario metadata (for gnc replay --drive) is kept, exactly.
  const std::vector<mcap::Metadata> meta = mcap::read_metadata(file);
  const std::vector<mcap::Metadata> ref_meta = mcap::read_metadata(dir + "/ref.mcap");
  ASSERT_EQ(meta.size(), 1u);
  ASSERT_EQ(ref_meta.size(), 1u);
  EXPECT_EQ(meta[0].name, ref_meta[0].name);
  EXPECT_EQ(meta[0].metadata, ref_meta[0].metadata);
  // Every topic: a prefix of the in-process run, message for message (node statuses, which
  // four writers publish, in any order).
  const Recording rec = read_recording(file);
  ASSERT_TRUE(rec.payloads.count("gnc/tick")) << report(r);
  ASSERT_GT(rec.payloads.at("gnc/tick").size(), 10u) << report(r);
  for (auto [topic, msgs] : rec.payloads) {
    auto full = reference.payloads.at(topic);
    ASSERT_LE(msgs.size(), full.size()) << topic;
    if (topic == "gnc/node_status") {
      std::sort(msgs.begin(), msgs.end());
      std::sort(full.begin(), full.end());
      EXPECT_TRUE(std::includes(full.begin(), full.end(), msgs.begin(), msgs.end())) << topic;
      continue;
    }
    for (size_t i = 0; i < msgs.size(); ++i) ASSERT_EQ(msgs[i], full[i]) << topic << " message " << i;
  }
  EXPECT_LT(rec.payloads.at("gnc/tick").size(), reference.payloads.at("gnc/tick").size());  // killed mid-run
  std::cout << "recovered " << rec.payloads.at("gnc/tick").size() << " of " << reference.payloads.at("gnc/tick").size()
            << " ticks; newest message " << (kill_ns - rec.last_log_ns) / 1e6 << " ms before the kill\n";
  // What is lost is the last second (the open chunk) plus the writing thread's latency (at most
  // one 50 ms poll and a chunk write, with margin for a loaded machine).
  EXPECT_GE(rec.last_log_ns + 1'000'000'000ull + 500'000'000ull, kill_ns)
      << "newest recovered message " << (kill_ns - rec.last_log_ns) / 1e6 << " ms before the kill";
  fs::remove_all(dir);
}

}  // namespace
