// Internal: the per-topic operations DdsBus and the recording helpers need, behind one
// interface indexed by gnc::msg::Topic, so that the rest of the library is written once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <optional>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::dds::detail {

class TopicOps {
 public:
  virtual ~TopicOps() = default;
  virtual const char* type_name() const = 0;
  // A new type support object (the generated PubSubType) to register with a participant.
  virtual eprosima::fastdds::dds::TopicDataType* new_type_support() const = 0;
  virtual bool write(eprosima::fastdds::dds::DataWriter& w, const msg::Message& m) const = 0;
  // Takes the next sample: false when the reader holds none. `out` is left empty for samples
  // without valid data (disposals, unregistrations); `info` is always filled.
  virtual bool take(eprosima::fastdds::dds::DataReader& r, std::optional<msg::Message>& out,
                    eprosima::fastdds::dds::SampleInfo& info) const = 0;
  virtual std::vector<std::uint8_t> serialize(const msg::Message& m) const = 0;
  virtual msg::Message deserialize(const std::uint8_t* data, std::size_t size) const = 0;
};

const TopicOps& topic_ops(msg::Topic t);

}  // namespace gnc::dds::detail
