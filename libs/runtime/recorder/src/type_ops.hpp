// The project types behind one interface, indexed by gnc::msg::Topic: the generated PubSubType
// (for its name and largest serialized size) and a typed write (named topics' writers).
#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "gnc/msg/messages.hpp"

namespace gnc::recorder::detail {

struct TypeOps {
  virtual ~TypeOps() = default;
  virtual eprosima::fastdds::dds::TopicDataType* new_type() const = 0;
  virtual bool write(eprosima::fastdds::dds::DataWriter& w, const msg::Message& m) const = 0;
};

const TypeOps& type_ops(msg::Topic t);

}  // namespace gnc::recorder::detail
