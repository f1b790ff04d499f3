// DDS topics outside the project's eight that carry a project type, e.g. "gnc/load/07" of type
// gnc/imu (the recorder load test), or a second launch's topics under other names. Writers and
// readers on their own loopback participant, with the QoS of the type's project topic.
//   gnc record --extra-topic gnc/load/07=gnc/imu ...
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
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
struct NamedEndpoint;
}

// One participant with a reader (readers = true) or a writer per named topic.
class NamedTopicEndpoints {
 public:
  NamedTopicEndpoints(const dds::DdsConfig& cfg, const std::vector<NamedTopic>& topics, bool readers,
                      const std::string& participant_name);
  ~NamedTopicEndpoints();  // writers: waits up to cfg.timeout_s for acknowledgements first
  NamedTopicEndpoints(const NamedTopicEndpoints&) = delete;
  NamedTopicEndpoints& operator=(const NamedTopicEndpoints&) = delete;

  // Writers: writes m (of topic i's type) on topic i; throws std::runtime_error on failure.
  void write(std::size_t i, const msg::Message& m);
  // Readers: the oldest received sample (topic index, value); false when none arrives within
  // timeout_s.
  bool take(std::pair<std::size_t, msg::Message>& out, double timeout_s);
  std::size_t pending() const;       // readers: samples received, not yet taken
  int matched(std::size_t i) const;  // remote readers (writers) or writers (readers) matched
  bool flush(double timeout_s);      // writers: every sample acknowledged
  const std::vector<NamedTopic>& topics() const { return topics_; }

 private:
  friend struct detail::NamedEndpoint;
  void push(std::size_t i, msg::Message m);

  dds::DdsConfig cfg_;
  std::vector<NamedTopic> topics_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::vector<std::unique_ptr<detail::NamedEndpoint>> endpoints_;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<std::pair<std::size_t, msg::Message>> queue_;
};

}  // namespace gnc::recorder
