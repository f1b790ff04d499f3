// The recorder's DDS side: one participant and, per recorded topic, a reader that takes each
// sample as the serialized bytes that came on the wire (a TopicDataType named after the topic's
// type that copies the payload: nothing is decoded and encoded again), with the reception time
// and the writer's source timestamp. The recorder's writing thread polls them (no listener runs
// per sample on Fast DDS's receive thread).
//
// Never slowing the writers: a reader keeps the last kStreamSampleLimit samples of a stream
// (KEEP_LAST where the topic is KEEP_ALL), so it acknowledges every sample it accepts and a
// writer never blocks on the recorder; a sample it had to overwrite before it was taken shows as
// a gap in its writer's sequence numbers and is counted as lost. The participant announces a
// short liveliness lease, so that the writers drop a recorder that died or stopped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gnc/dds/dds_config.hpp"
#include "gnc/recorder/named_topics.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace gnc::recorder::detail {

struct RawSample {
  std::size_t topic = 0;            // index into RawReaders' topics
  std::vector<std::uint8_t> bytes;  // 4-byte encapsulation header + CDR body, as received
  std::uint64_t log_ns = 0;         // reception time (system clock, ns since the epoch)
  std::uint64_t publish_ns = 0;     // the writer's source timestamp
};

struct RawReaderSettings {
  double lease_s = 2.0;  // liveliness lease the participant announces
};

class RawReaders {
 public:
  // Throws std::runtime_error when the participant or an endpoint cannot be created.
  RawReaders(const dds::DdsConfig& cfg, const std::vector<NamedTopic>& topics, const RawReaderSettings& s);
  ~RawReaders();
  RawReaders(const RawReaders&) = delete;
  RawReaders& operator=(const RawReaders&) = delete;

  // Appends every sample received so far, topic by topic; returns how many.
  std::size_t take(std::vector<RawSample>& out);
  int matched(std::size_t i) const;  // remote writers matched with the reader of topic i
  int matched_total() const;         // ... summed over the topics
  std::uint64_t lost() const;        // samples of matched writers that never reached take()

  struct Endpoint;

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
};

}  // namespace gnc::recorder::detail
