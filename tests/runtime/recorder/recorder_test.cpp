// The DDS recorder in process: a DdsBus publisher on a leased (private) loopback domain, the
// recorder matched before publishing; every sample ends in the file, in order, with sequence
// numbers 1..N; a transient-local sample written before the recorder existed is recorded too;
// unselected topics are not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <filesystem>
#include <map>
#include <thread>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/domain_lease.hpp"
#include "gnc/dds/topic_types.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/recorder/recorder.hpp"

namespace fs = std::filesystem;
using namespace gnc;

namespace {
bool wait_for(const std::function<bool()>& ok, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!ok()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}
}  // namespace

TEST(Recorder, RecordsEverySampleOfTheSelectedTopics) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  const fs::path file = fs::temp_directory_path() / ("gnc_recorder_test_" + std::to_string(::getpid()) + "_dds.mcap");
  constexpr uint32_t kN = 200;
  dds::DdsBus pub(cfg, "test-publisher");
  for (msg::Topic t : {msg::Topic::Tick, msg::Topic::BankCommand, msg::Topic::RunResult}) pub.advertise(t);
  pub.publish(msg::RunResult{msg::RunStatus::Completed, "before the recorder", 7, 0.7, 1, 2, 3, 4, 5});

  recorder::RecorderOptions o;
  o.dds = cfg;
  o.topics = {msg::Topic::Tick, msg::Topic::RunResult};
  o.out_path = file.string();
  o.compression = mcap::Compression::None;
  recorder::Recorder rec(o);
  rec.start();
  // Discovery is not symmetric in time: wait for the writer's and the reader's side.
  ASSERT_TRUE(wait_for([&] { return pub.matched_readers(msg::Topic::Tick) >= 1; }, 20.0));
  ASSERT_TRUE(wait_for([&] { return rec.matched_writers(msg::Topic::Tick) >= 1; }, 20.0));
  EXPECT_EQ(pub.matched_readers(msg::Topic::BankCommand), 0);  // not recorded: no reader
  EXPECT_EQ(rec.matched_writers(msg::Topic::BankCommand), 0);
  for (uint32_t k = 0; k < kN; ++k) {
    pub.publish(msg::Tick{k, 0.1 * k, 1, k + 1 == kN});
    pub.publish(msg::BankCommand{k});
  }
  ASSERT_TRUE(pub.flush(20.0));
  const recorder::TopicCounts c = rec.stop();
  EXPECT_EQ(c[static_cast<int>(msg::Topic::Tick)], kN);
  EXPECT_EQ(c[static_cast<int>(msg::Topic::RunResult)], 1u);
  EXPECT_EQ(c[static_cast<int>(msg::Topic::BankCommand)], 0u);

  mcap::Reader r(file.string());
  r.verify();
  EXPECT_EQ(r.statistics().message_count, kN + 1);
  mcap::MessageStream st = r.messages();
  mcap::Message m;
  uint32_t ticks = 0;
  while (st.next(m)) {
    const std::string& topic = r.channels().at(m.channel_id).topic;
    if (topic == "gnc/run_result") {
      EXPECT_EQ(std::get<msg::RunResult>(dds::deserialize(msg::Topic::RunResult, m.data)).message, "before the recorder");
      continue;
    }
    ASSERT_EQ(topic, "gnc/tick");
    EXPECT_EQ(m.sequence, ticks + 1);
    EXPECT_EQ(std::get<msg::Tick>(dds::deserialize(msg::Topic::Tick, m.data)).tick_number, ticks);  // writing order
    ++ticks;
  }
  EXPECT_EQ(ticks, kN);
  fs::remove(file);
}

// A publisher that never pauses cannot hold stop(): it returns within quiet_s + drain_limit_s,
// with a finalised file whose sequence numbers are still 1..N.
TEST(Recorder, StopIsBoundedWhileSamplesKeepArriving) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  const fs::path file = fs::temp_directory_path() / ("gnc_recorder_test_" + std::to_string(::getpid()) + "_busy.mcap");
  recorder::RecorderOptions o;
  o.dds = cfg;
  o.topics = {msg::Topic::Tick};
  o.out_path = file.string();
  o.quiet_s = 0.2;
  o.drain_limit_s = 0.5;
  recorder::Recorder rec(o);
  rec.start();
  std::atomic<bool> done{false};
  dds::DdsBus pub(cfg, "test-publisher");
  pub.advertise(msg::Topic::Tick);
  ASSERT_TRUE(wait_for([&] { return pub.matched_readers(msg::Topic::Tick) >= 1; }, 20.0));
  std::thread writer([&] {
    for (uint32_t k = 0; !done; ++k) {
      pub.publish(msg::Tick{k});
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // far below quiet_s
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto t0 = std::chrono::steady_clock::now();
  const recorder::TopicCounts c = rec.stop();
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  done = true;
  writer.join();
  EXPECT_LT(stop_s, 0.5 + 0.2 + 1.0);  // limit + one quiet wait + slack for a loaded machine
  EXPECT_GT(c[0], 10u);
  mcap::Reader r(file.string());
  r.verify();
  EXPECT_EQ(r.statistics().message_count, c[0]);
  fs::remove(file);
}
