#include "gnc/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantFactoryQos.hpp>
#include <mutex>

namespace fdds = eprosima::fastdds::dds;

namespace gnc::dds {

namespace {

// The identity is bound to the participant's GUID, so it is set once the GUID is known.
bool announce(fdds::DomainParticipant& p, const LaunchMembership& m) {
  fdds::DomainParticipantQos qos;
  p.get_qos(qos);
  const std::vector<std::uint8_t> data = identity_user_data(m, detail::prefix_of(p.guid().guidPrefix));
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(data.begin(), data.end()));
  return p.set_qos(qos) == ReturnCode_t::RETCODE_OK;
}

}  // namespace

fdds::DomainParticipant* create_participant(const DdsConfig& cfg, const fdds::DomainParticipantQos& qos,
                                            fdds::DomainParticipantListener* listener) {
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  const auto domain = static_cast<fdds::DomainId_t>(cfg.domain_id);
  if (!cfg.launch) return factory->create_participant(domain, qos, listener, fdds::StatusMask::none());
  // Created disabled, so that its first announcement already carries the identity: its GUID is
  // known before enable().
  fdds::DomainParticipant* p = nullptr;
  {
    static std::mutex factory_qos;  // the factory's QoS is process-wide
    std::lock_guard<std::mutex> lk(factory_qos);
    fdds::DomainParticipantFactoryQos fq;
    factory->get_qos(fq);
    const bool autoenable = fq.entity_factory().autoenable_created_entities;
    fq.entity_factory().autoenable_created_entities = false;
    factory->set_qos(fq);
    p = factory->create_participant(domain, qos, listener, fdds::StatusMask::none());
    fq.entity_factory().autoenable_created_entities = autoenable;
    factory->set_qos(fq);
  }
  if (p == nullptr) return nullptr;
  const eprosima::fastrtps::rtps::GuidPrefix_t before = p->guid().guidPrefix;
  // A GUID that changes at enable (DDS-Security derives it from the identity certificate) is
  // announced again, and the peers hold this participant's samples until it checks.
  if (!announce(*p, *cfg.launch) || p->enable() != ReturnCode_t::RETCODE_OK ||
      (p->guid().guidPrefix != before && !announce(*p, *cfg.launch))) {
    factory->delete_participant(p);
    return nullptr;
  }
  return p;
}

}  // namespace gnc::dds
