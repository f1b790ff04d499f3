// A recording read back for replay: the project-topic messages of an MCAP file (channels named
// after the DDS topics, e.g. "gnc/tick", CDR payloads), decoded, in log-time order, and the
// resolved scenario the recorder stored (metadata "gnc.scenario", if any).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::replay {

struct RecordedMessage {
  msg::Topic topic;
  std::uint64_t log_time_ns = 0;
  std::uint32_t sequence = 0;
  msg::Message value;
};

struct Recording {
  std::string path;
  std::vector<RecordedMessage> messages;  // log-time order (ties: file order)
  std::optional<std::string> scenario_yaml;
  std::vector<std::string> other_topics;  // channels that are not project topics (not loaded)
};

// Verifies the whole file first (every CRC, the summary against the chunks), so a truncated or
// corrupt file fails before anything is published. topics: the topics to load (empty: all).
// Throws mcap::Error naming the file (and offset, or channel and sequence of a payload that
// does not decode).
Recording load_recording(const std::string& path, const std::vector<msg::Topic>& topics = {});

// The topic named by an MCAP channel ("gnc/tick"), if it is a project topic.
std::optional<msg::Topic> topic_by_name(const std::string& name);

}  // namespace gnc::replay
