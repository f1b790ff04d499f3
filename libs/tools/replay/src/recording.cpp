#include "gnc/replay/recording.hpp"

#include <algorithm>
#include <map>

#include "gnc/dds/topic_types.hpp"
#include "gnc/mcap/error.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/recorder/mcap_sink.hpp"

namespace gnc::replay {

std::optional<msg::Topic> topic_by_name(const std::string& name) {
  for (int i = 0; i < msg::kTopicCount; ++i)
    if (name == msg::topic_name(static_cast<msg::Topic>(i))) return static_cast<msg::Topic>(i);
  return std::nullopt;
}

Recording load_recording(const std::string& path, const std::vector<msg::Topic>& topics) {
  Recording rec;
  rec.path = path;
  mcap::Reader reader(path);
  reader.verify();
  std::map<std::uint16_t, msg::Topic> wanted;
  for (const auto& [id, ch] : reader.channels()) {
    const std::optional<msg::Topic> t = topic_by_name(ch.topic);
    if (!t) {
      rec.other_topics.push_back(ch.topic);
      continue;
    }
    if (ch.message_encoding != "cdr")
      throw mcap::Error(path + ": channel " + ch.topic + " has message encoding '" + ch.message_encoding +
                        "', expected cdr");
    if (topics.empty() || std::find(topics.begin(), topics.end(), *t) != topics.end()) wanted[id] = *t;
  }
  mcap::MessageStream stream = reader.messages();
  mcap::Message m;
  while (stream.next(m)) {
    const auto it = wanted.find(m.channel_id);
    if (it == wanted.end()) continue;
    try {
      rec.messages.push_back({it->second, m.log_time, m.sequence, dds::deserialize(it->second, m.data)});
    } catch (const std::exception& e) {
      throw mcap::Error(path + ": channel " + msg::topic_name(it->second) + ", sequence " +
                        std::to_string(m.sequence) + ": " + e.what());
    }
  }
  for (const mcap::Metadata& md : mcap::read_metadata(path)) {
    if (md.name != recorder::kScenarioMetadataName) continue;
    const auto y = md.metadata.find(recorder::kScenarioMetadataKey);
    if (y != md.metadata.end()) rec.scenario_yaml = y->second;
  }
  return rec;
}

}  // namespace gnc::replay
