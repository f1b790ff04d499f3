// The MCAP sink through the in-process tap: schemas (omgidl, DDS type name, IDL text), channels
// (cdr, QoS metadata), per-channel sequence numbers and payloads that deserialize to the
// messages published, read back with gnc::mcap::Reader.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>

#include "gnc/bus/in_process_bus.hpp"
#include "gnc/dds/topic_types.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/recorder/bus_tap.hpp"
#include "gnc/recorder/mcap_sink.hpp"

namespace fs = std::filesystem;
using namespace gnc;

namespace {
fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("gnc_recorder_test_" + std::to_string(::getpid()) + "_" + name);
}
}  // namespace

TEST(McapSink, QosMetadataFollowsTopicQos) {
  const auto tick = recorder::qos_metadata(msg::Topic::Tick);
  EXPECT_EQ(tick.at("reliability"), "reliable");
  EXPECT_EQ(tick.at("durability"), "volatile");
  EXPECT_EQ(tick.at("history"), "keep_all");
  EXPECT_EQ(tick.at("history_depth"), "10000");
  const auto ref = recorder::qos_metadata(msg::Topic::ReferenceTrajectory);
  EXPECT_EQ(ref.at("durability"), "transient_local");
  EXPECT_EQ(ref.at("history"), "keep_last");
  EXPECT_EQ(ref.at("history_depth"), "1000");
  EXPECT_EQ(recorder::qos_metadata(msg::Topic::RunResult).at("history_depth"), "16");
}

TEST(McapSink, TapWritesEveryDeliveredMessageOfTheSelectedTopics) {
  const fs::path file = temp_file("tap.mcap");
  const std::vector<msg::Topic> topics = {msg::Topic::Tick, msg::Topic::ImuSample};
  {
    bus::InProcessBus bus;
    recorder::McapSink sink;
    sink.open(file.string(), topics, mcap::Compression::Lz4);
    recorder::tap_bus(bus, sink, topics);
    for (uint32_t k = 0; k < 5; ++k) {
      bus.publish(msg::Tick{k, 0.5 * k, 1, k == 4});
      bus.publish(msg::ImuSample{k, 0.5 * k, 1.0 + k, 0.25 * k});
      bus.publish(msg::BankCommand{});  // not selected
    }
    EXPECT_EQ(bus.run(), 15u);
    EXPECT_EQ(sink.total(), 10u);
    sink.close();
  }
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  mcap::Reader r(file.string());
  r.verify();
  ASSERT_EQ(r.schemas().size(), 2u);
  ASSERT_EQ(r.channels().size(), 2u);
  std::map<std::string, msg::Topic> by_name;
  for (msg::Topic t : topics) by_name[msg::topic_name(t)] = t;
  for (const auto& [id, ch] : r.channels()) {
    const msg::Topic t = by_name.at(ch.topic);
    EXPECT_EQ(ch.message_encoding, "cdr");
    EXPECT_EQ(ch.metadata, recorder::qos_metadata(t));
    const mcap::Schema& s = r.schemas().at(ch.schema_id);
    EXPECT_EQ(s.name, dds::type_name(t));
    EXPECT_EQ(s.encoding, "omgidl");
    EXPECT_EQ(std::string(s.data.begin(), s.data.end()), dds::idl_text(t));
  }
  mcap::MessageStream st = r.messages();
  mcap::Message m;
  std::map<std::string, uint32_t> seq;
  while (st.next(m)) {
    const std::string& topic = r.channels().at(m.channel_id).topic;
    EXPECT_EQ(m.sequence, ++seq[topic]);
    EXPECT_EQ(m.publish_time, m.log_time);
    const msg::Message back = dds::deserialize(by_name.at(topic), m.data);
    if (topic == "gnc/tick") {
      EXPECT_EQ(std::get<msg::Tick>(back).tick_number, m.sequence - 1);
      EXPECT_EQ(std::get<msg::Tick>(back).final, m.sequence == 5);
    } else {
      EXPECT_EQ(std::get<msg::ImuSample>(back).drag_mps2, 1.0 + (m.sequence - 1));
    }
  }
  EXPECT_EQ(seq["gnc/tick"], 5u);
  EXPECT_EQ(seq["gnc/imu"], 5u);
  fs::remove(file);
}
