#include "gnc/recorder/mcap_sink.hpp"

#include <chrono>
#include <filesystem>

#include "gnc/dds/topic_qos.hpp"
#include "gnc/dds/topic_types.hpp"

namespace gnc::recorder {

namespace fdds = eprosima::fastdds::dds;

std::map<std::string, std::string> qos_metadata(msg::Topic t) {
  const fdds::DataWriterQos q = dds::writer_qos(t, 1.0);
  const bool keep_all = q.history().kind == fdds::KEEP_ALL_HISTORY_QOS;
  return {
      {"reliability", q.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best_effort"},
      {"durability", q.durability().kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS ? "transient_local" : "volatile"},
      {"history", keep_all ? "keep_all" : "keep_last"},
      // KEEP_ALL: the writer's limit of unacknowledged samples.
      {"history_depth", std::to_string(keep_all ? q.resource_limits().max_samples_per_instance : q.history().depth)},
  };
}

mcap::Metadata scenario_metadata(const std::string& scenario_yaml) {
  return {kScenarioMetadataName, {{kScenarioMetadataKey, scenario_yaml}}};
}

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

void McapSink::open(const std::string& path, const std::vector<msg::Topic>& topics, mcap::Compression compression,
                    const std::vector<NamedTopic>& named, const mcap::ChunkLimits& chunk) {
  mcap::WriterOptions o;
  o.compression = compression;
  o.chunk = chunk;
  // A device or pipe (e.g. /dev/full) cannot take a temporary name and a rename.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  o.write_in_place = !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
                     !std::filesystem::is_directory(st);
  writer_.open(path, o);
  topics_ = topics;
  for (msg::Topic t : topics) {
    const std::uint16_t schema = writer_.add_schema(dds::type_name(t), "omgidl", std::string(dds::idl_text(t)));
    channel_[static_cast<int>(t)] = writer_.add_channel(msg::topic_name(t), "cdr", schema, qos_metadata(t));
  }
  for (const NamedTopic& n : named) {
    const std::uint16_t schema = writer_.add_schema(dds::type_name(n.type), "omgidl", std::string(dds::idl_text(n.type)));
    named_channel_.push_back(writer_.add_channel(n.name, "cdr", schema, qos_metadata(n.type)));
  }
  named_counts_.assign(named.size(), 0);
}

void McapSink::put(std::uint16_t channel, std::uint64_t& count, const std::uint8_t* data, std::size_t size,
                   std::uint64_t log_time_ns, std::uint64_t publish_time_ns) {
  writer_.write(channel, static_cast<std::uint32_t>(count + 1), log_time_ns, publish_time_ns, data, size);
  ++count;
}

void McapSink::write_raw(std::size_t slot, const std::uint8_t* data, std::size_t size, std::uint64_t log_time_ns,
                         std::uint64_t publish_time_ns) {
  if (slot < topics_.size()) {
    const int t = static_cast<int>(topics_[slot]);
    put(channel_[t], counts_[t], data, size, log_time_ns, publish_time_ns);
  } else {
    const std::size_t i = slot - topics_.size();
    put(named_channel_.at(i), named_counts_[i], data, size, log_time_ns, publish_time_ns);
  }
}

void McapSink::add_metadata(const mcap::Metadata& m) { writer_.add_metadata(m.name, m.metadata); }

void McapSink::write(const msg::Message& m, std::uint64_t log_time_ns) {
  const int i = static_cast<int>(msg::topic_of(m));
  if (channel_[i] == 0) return;
  const std::vector<std::uint8_t> bytes = dds::serialize(m);
  put(channel_[i], counts_[i], bytes.data(), bytes.size(), log_time_ns, log_time_ns);
}

void McapSink::close() {
  if (writer_.is_open()) writer_.close();
}

std::uint64_t McapSink::total() const {
  std::uint64_t n = 0;
  for (std::uint64_t c : counts_) n += c;
  for (std::uint64_t c : named_counts_) n += c;
  return n;
}

std::string counts_text(const TopicCounts& c, const std::vector<msg::Topic>& topics) {
  std::string s;
  for (msg::Topic t : topics)
    s += std::string(s.empty() ? "" : ", ") + msg::topic_name(t) + " " + std::to_string(c[static_cast<int>(t)]);
  return s;
}

}  // namespace gnc::recorder
