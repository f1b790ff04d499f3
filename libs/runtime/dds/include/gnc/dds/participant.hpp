// The one place where gnc creates a DDS participant (DdsBus, the recorder's raw readers). The QoS
// is participant_qos(cfg, name) (loopback-only transports, dds_config.hpp) or one derived from
// it; a launch member (cfg.launch) also announces its launch identity in the user_data, bound to
// its GUID (launch_identity.hpp), before its first announcement.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <string>

#include "gnc/dds/dds_config.hpp"
#include "gnc/dds/launch_identity.hpp"

namespace gnc::dds {

// Null when Fast DDS cannot create or enable it. The listener (may be null) gets the discovery
// callbacks only (status mask none: the endpoints have their own listeners).
eprosima::fastdds::dds::DomainParticipant* create_participant(const DdsConfig& cfg,
                                                              const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                                              eprosima::fastdds::dds::DomainParticipantListener* listener);
inline eprosima::fastdds::dds::DomainParticipant* create_participant(
    const DdsConfig& cfg, const std::string& name, eprosima::fastdds::dds::DomainParticipantListener* listener) {
  return create_participant(cfg, participant_qos(cfg, name), listener);  // validates cfg
}

}  // namespace gnc::dds

namespace gnc::dds::detail {

inline GuidPrefix prefix_of(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  GuidPrefix out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = p.value[i];
  return out;
}

}  // namespace gnc::dds::detail
