// DDS topics outside the project's eight that carry a project type, e.g. "gnc/load/07" of type
// gnc/imu (the recorder load test), or a second launch's topics under other names, with the QoS
// of the type's project topic.
//   gnc record --extra-topic gnc/load/07=gnc/imu ...
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "gnc/dds/dds_config.hpp"
#include "gnc/msg/messages.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace gnc::recorder {

struct NamedTopic {
  std::string name;  // DDS topic name
  msg::Topic type;   // the project topic whose type (and QoS) it uses
};

// "NAME=TYPE" with TYPE a project topic name; throws std::invalid_argument naming the text.
NamedTopic parse_named_topic(const std::string& text);

namespace detail {
struct NamedWriter;
}

// One participant with a writer per named topic (what `gnc bench record` publishes; the
// recorder reads named topics like project ones, raw_readers.hpp).
class NamedTopicWriters {
 public:
  NamedTopicWriters(const dds::DdsConfig& cfg, const std::vector<NamedTopic>& topics, const std::string& participant_name);
  ~NamedTopicWriters();  // waits up to cfg.timeout_s for acknowledgements first
  NamedTopicWriters(const NamedTopicWriters&) = delete;
  NamedTopicWriters& operator=(const NamedTopicWriters&) = delete;

  // Writes m (of topic i's type) on topic i; throws std::runtime_error on failure.
  void write(std::size_t i, const msg::Message& m);
  int matched(std::size_t i) const;  // remote readers matched
  bool flush(double timeout_s);      // every sample acknowledged
  const std::vector<NamedTopic>& topics() const { return topics_; }

 private:
  dds::DdsConfig cfg_;
  std::vector<NamedTopic> topics_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::vector<std::unique_ptr<detail::NamedWriter>> writers_;
};

}  // namespace gnc::recorder
