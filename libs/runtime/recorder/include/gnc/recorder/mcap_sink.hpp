// The MCAP side of a recording: one schema per topic type (encoding "omgidl", name the DDS type
// name, data the IDL text), one channel per recorded topic (topic = DDS topic name, message
// encoding "cdr", metadata = the topic's QoS: "reliability", "durability", "history",
// "history_depth"), and messages whose payload is gnc::dds::serialize(m), with per-channel
// sequence numbers 1, 2, 3 ... Schemas and channels are written at open(), so a file holds
// every selected channel even when a topic stays silent.
// Not thread-safe (like mcap::Writer): one thread makes all calls.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/records.hpp"
#include "gnc/mcap/writer.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/recorder/named_topics.hpp"

namespace gnc::recorder {

using TopicCounts = std::array<std::uint64_t, msg::kTopicCount>;

// The channel metadata of topic t (its QoS from gnc/dds/topic_qos.hpp, as strings).
std::map<std::string, std::string> qos_metadata(msg::Topic t);

// The metadata record that carries a run's resolved scenario (scenario::dump_scenario text)
// under key "yaml"; `gnc replay --drive` takes the scenario from it.
inline constexpr const char* kScenarioMetadataName = "gnc.scenario";
inline constexpr const char* kScenarioMetadataKey = "yaml";
mcap::Metadata scenario_metadata(const std::string& scenario_yaml);

// Nanoseconds since the Unix epoch (system clock).
std::uint64_t now_ns();

class McapSink {
 public:
  // Opens path (written as path.tmp until close(); a device or pipe such as /dev/full is
  // written in place) and adds schemas and channels of `topics`.
  // Throws mcap::Error on a file problem.
  // named: further channels (named_topics.hpp), each with the schema and QoS of its type.
  // chunk: when chunks are closed (at most that much of the recording is lost by a kill).
  void open(const std::string& path, const std::vector<msg::Topic>& topics, mcap::Compression compression,
            const std::vector<NamedTopic>& named = {}, const mcap::ChunkLimits& chunk = {});
  // Writes a metadata record now (e.g. scenario_metadata(...)).
  void add_metadata(const mcap::Metadata& m);
  // Records m when its topic was selected (others are ignored); publish time = log time.
  void write(const msg::Message& m, std::uint64_t log_time_ns);
  // Records serialized bytes (as on the wire) on channel `slot`: the slot-th of open()'s
  // `topics`, then of `named`. Sequence numbers 1, 2, ... per channel.
  void write_raw(std::size_t slot, const std::uint8_t* data, std::size_t size, std::uint64_t log_time_ns,
                 std::uint64_t publish_time_ns);
  // Writes the open chunk when it is older than its time limit (call it periodically).
  void flush_due() { writer_.flush_due(); }
  // Finalises and renames the file. No-op when not open.
  void close();
  bool is_open() const { return writer_.is_open(); }
  const std::string& path() const { return writer_.path(); }
  std::uint64_t chunks() const { return writer_.chunk_count(); }
  const TopicCounts& counts() const { return counts_; }
  const std::vector<std::uint64_t>& named_counts() const { return named_counts_; }
  std::uint64_t total() const;  // project and named channels

 private:
  void put(std::uint16_t channel, std::uint64_t& count, const std::uint8_t* data, std::size_t size,
           std::uint64_t log_time_ns, std::uint64_t publish_time_ns);

  mcap::Writer writer_;
  std::vector<msg::Topic> topics_;                         // slots 0 .. topics_.size() - 1
  std::array<std::uint16_t, msg::kTopicCount> channel_{};  // 0: not recorded
  TopicCounts counts_{};
  std::vector<std::uint16_t> named_channel_;
  std::vector<std::uint64_t> named_counts_;
};

// "gnc/tick 313, gnc/truth_state 312, ..." (recorded topics only).
std::string counts_text(const TopicCounts& c, const std::vector<msg::Topic>& topics);

}  // namespace gnc::recorder
