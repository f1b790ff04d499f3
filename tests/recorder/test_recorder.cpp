// The DDS recorder in process: a DdsBus publisher on a leased (private) loopback domain, the
// recorder matched before publishing; every sample ends in the file, in order, with sequence
// numbers 1..N; a transient-local sample written before the recorder existed is recorded too;
// unselected topics are not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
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
  ASSERT_TRUE(wait_for([&] { return pub.matched_readers(msg::Topic::Tick) >= 1; }, 20.0));
  EXPECT_EQ(pub.matched_readers(msg::Topic::BankCommand), 0);  // not recorded: no reader
  EXPECT_EQ(rec.matched_writers(msg::Topic::Tick), 1);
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
    EXPECT_EQ(std::get<msg::Tick>(dds::deserialize(msg::Topic::Tick, m.data)).tick, ticks);  // writing order
    ++ticks;
  }
  EXPECT_EQ(ticks, kN);
  fs::remove(file);
}
