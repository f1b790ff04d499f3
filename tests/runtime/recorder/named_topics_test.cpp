// Named topics of project types (gnc record --extra-topic): parsing, and the recorder taking
// every sample of three named topics from NamedTopicWriters (own channels with the
// type's schema and QoS, sequence numbers 1..N, payloads that decode to what was written).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "gnc/dds/domain_lease.hpp"
#include "gnc/dds/topic_types.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/recorder/named_topics.hpp"
#include "gnc/recorder/recorder.hpp"

namespace fs = std::filesystem;
using namespace gnc;

TEST(NamedTopics, Parse) {
  const recorder::NamedTopic t = recorder::parse_named_topic("gnc/load/03=gnc/imu");
  EXPECT_EQ(t.name, "gnc/load/03");
  EXPECT_EQ(t.type, msg::Topic::ImuSample);
  EXPECT_THROW(recorder::parse_named_topic("gnc/load/03"), std::invalid_argument);
  EXPECT_THROW(recorder::parse_named_topic("gnc/load/03=gnc/nope"), std::invalid_argument);
  EXPECT_THROW(recorder::parse_named_topic("gnc/tick=gnc/tick"), std::invalid_argument);
}

TEST(NamedTopics, RecorderTakesEverySampleOfEachNamedTopic) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  const fs::path file = fs::temp_directory_path() / ("gnc_named_topics_" + std::to_string(::getpid()) + ".mcap");
  const std::vector<recorder::NamedTopic> topics = {
      {"load/a", msg::Topic::ImuSample}, {"load/b", msg::Topic::ImuSample}, {"load/c", msg::Topic::BankCommand}};
  constexpr uint32_t kN = 500;
  recorder::RecorderOptions o;
  o.dds = cfg;
  o.topics = {msg::Topic::Tick};
  o.extra_topics = topics;
  o.out_path = file.string();
  recorder::Recorder rec(o);
  rec.start();
  {
    recorder::NamedTopicWriters w(cfg, topics, "test-named-writer");
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    for (std::size_t i = 0; i < topics.size(); ++i)
      while ((w.matched(i) < 1 || rec.matched_extra_writers(i) < 1) && std::chrono::steady_clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    for (std::size_t i = 0; i < topics.size(); ++i) ASSERT_EQ(w.matched(i), 1) << topics[i].name;
    for (uint32_t k = 0; k < kN; ++k) {
      w.write(0, msg::ImuSample{k, 0.1 * k, 1.0 * k, 2.0});
      w.write(1, msg::ImuSample{k, 0.1 * k, -1.0 * k, 3.0});
      if (k % 2 == 0) w.write(2, msg::BankCommand{k, 0.1 * k, 0.5});
    }
    ASSERT_TRUE(w.flush(20.0));
  }
  rec.stop();
  EXPECT_EQ(rec.extra_counts(), (std::vector<std::uint64_t>{kN, kN, kN / 2}));
  mcap::Reader r(file.string());
  r.verify();
  std::map<std::string, std::uint16_t> channel;
  for (const auto& [id, ch] : r.channels()) {
    channel[ch.topic] = id;
    if (ch.topic == "load/c") {
      EXPECT_EQ(r.schemas().at(ch.schema_id).name, dds::type_name(msg::Topic::BankCommand));
      EXPECT_EQ(ch.metadata.at("reliability"), "reliable");
    }
  }
  ASSERT_EQ(channel.size(), 4u);  // gnc/tick + three named
  mcap::MessageStream s = r.messages();
  mcap::Message m;
  std::map<std::uint16_t, std::uint32_t> seq;
  while (s.next(m)) {
    EXPECT_EQ(m.sequence, ++seq[m.channel_id]);
    if (m.channel_id == channel["load/b"]) {
      const auto v = std::get<msg::ImuSample>(dds::deserialize(msg::Topic::ImuSample, m.data));
      EXPECT_EQ(v.drag_mps2, -1.0 * v.tick);
      EXPECT_EQ(v.lift_mps2, 3.0);
    }
  }
  EXPECT_EQ(seq[channel["load/a"]], kN);
  fs::remove(file);
}
