#include "gnc/dds/dds_config.hpp"

#include <arpa/inet.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace gnc::dds {
namespace {

void check_ipv4(const std::vector<std::string>& list, const char* key) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    in_addr a{};
    if (inet_pton(AF_INET, list[i].c_str(), &a) != 1) {
      throw std::invalid_argument("DdsConfig." + std::string(key) + "[" + std::to_string(i) +
                                  "] = \"" + list[i] + "\" is not an IPv4 address");
    }
  }
}

eprosima::fastrtps::rtps::Locator_t udp_locator(const std::string& address) {
  eprosima::fastrtps::rtps::Locator_t loc;  // kind UDPv4; port 0: filled in by Fast DDS
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, address);
  return loc;
}

}  // namespace

void validate(const DdsConfig& cfg) {
  if (cfg.domain_id < 0 || cfg.domain_id > kMaxDomainId) {
    throw std::invalid_argument("DdsConfig.domain_id = " + std::to_string(cfg.domain_id) +
                                " is outside 0.." + std::to_string(kMaxDomainId));
  }
  check_ipv4(cfg.interfaces, "interfaces");
  check_ipv4(cfg.peers, "peers");
  if (!(cfg.timeout_s > 0.0) || !std::isfinite(cfg.timeout_s)) {
    throw std::invalid_argument("DdsConfig.timeout_s = " + std::to_string(cfg.timeout_s) +
                                " must be a positive number of seconds");
  }
  if (cfg.security) validate(*cfg.security);
}

eprosima::fastdds::dds::DomainParticipantQos participant_qos(const DdsConfig& cfg,
                                                             const std::string& name) {
  validate(cfg);
  namespace rtps = eprosima::fastdds::rtps;
  const std::vector<std::string> interfaces =
      cfg.interfaces.empty() ? std::vector<std::string>{"127.0.0.1"} : cfg.interfaces;
  const std::vector<std::string> peers =
      cfg.peers.empty() ? std::vector<std::string>{"127.0.0.1"} : cfg.peers;

  eprosima::fastdds::dds::DomainParticipantQos qos;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  auto shm = std::make_shared<rtps::SharedMemTransportDescriptor>();
  shm->port_queue_capacity(kShmPortQueue);
  shm->segment_size(kShmSegmentBytes);
  qos.transport().user_transports.push_back(shm);
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = interfaces;
  udp->maxInitialPeersRange = kMaxInitialPeersRange;
  qos.transport().user_transports.push_back(udp);

  auto& builtin = qos.wire_protocol().builtin;
  // Explicit unicast metatraffic locators: Fast DDS then adds no default multicast locator.
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficMulticastLocatorList.clear();
  for (const std::string& a : interfaces)
    builtin.metatrafficUnicastLocatorList.push_back(udp_locator(a));
  builtin.initialPeersList.clear();
  for (const std::string& a : peers) builtin.initialPeersList.push_back(udp_locator(a));
  // User data goes to the transports' default unicast locators (SHM, whitelisted UDP).
  qos.wire_protocol().default_unicast_locator_list.clear();
  qos.wire_protocol().default_multicast_locator_list.clear();
  if (cfg.security) add_security(qos, *cfg.security);
  return qos;
}

}  // namespace gnc::dds
