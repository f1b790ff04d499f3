// The participant set-up sends nothing off loopback by default (the QoS built, and the
// locators a participant really announces), opt-in multi-host settings, validation.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <mutex>

#include "gnc/dds/dds_config.hpp"
#include "samples.hpp"

namespace gnc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

bool is_loopback_udp(const rtps::Locator_t& l) {
  return l.kind == LOCATOR_KIND_UDPv4 && rtps::IPLocator::toIPv4string(l) == "127.0.0.1";
}

TEST(DdsConfig, DefaultQosSendsNothingOffLoopback) {
  const fdds::DomainParticipantQos q = participant_qos(DdsConfig{}, "t");
  EXPECT_FALSE(q.transport().use_builtin_transports);
  ASSERT_EQ(q.transport().user_transports.size(), 2u);
  int shm = 0, udp = 0;
  for (const auto& t : q.transport().user_transports) {
    if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t)) ++shm;
    if (auto u = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      ++udp;
      EXPECT_EQ(u->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
      EXPECT_EQ(u->maxInitialPeersRange, kMaxInitialPeersRange);
      EXPECT_GE(u->maxInitialPeersRange, 8u);
    }
  }
  EXPECT_EQ(shm, 1);
  EXPECT_EQ(udp, 1);
  const auto& b = q.wire_protocol().builtin;
  EXPECT_TRUE(b.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(q.wire_protocol().default_multicast_locator_list.empty());
  ASSERT_EQ(b.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_TRUE(is_loopback_udp(*b.metatrafficUnicastLocatorList.begin()));
  ASSERT_EQ(b.initialPeersList.size(), 1u);
  EXPECT_TRUE(is_loopback_udp(*b.initialPeersList.begin()));
}

TEST(DdsConfig, OptInInterfacesAndPeersReplaceLoopback) {
  DdsConfig cfg;
  cfg.interfaces = {"127.0.0.1"};
  cfg.peers = {"127.0.0.2", "127.0.0.3"};
  const fdds::DomainParticipantQos q = participant_qos(cfg, "t");
  const auto& b = q.wire_protocol().builtin;
  ASSERT_EQ(b.initialPeersList.size(), 2u);
  EXPECT_EQ(rtps::IPLocator::toIPv4string(*b.initialPeersList.begin()), "127.0.0.2");
  EXPECT_TRUE(b.metatrafficMulticastLocatorList.empty());
}

TEST(DdsConfig, BadValuesAreRejectedNamingTheKey) {
  DdsConfig cfg;
  cfg.interfaces = {"127.0.0.1", "eth0"};
  try {
    validate(cfg);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DdsConfig.interfaces[1] = \"eth0\""), std::string::npos)
        << e.what();
  }
  DdsConfig d;
  d.domain_id = 233;
  EXPECT_THROW(participant_qos(d, "t"), std::invalid_argument);
  d.domain_id = 0;
  d.peers = {"localhost"};
  EXPECT_THROW(validate(d), std::invalid_argument);
  d.peers.clear();
  d.timeout_s = 0.0;
  EXPECT_THROW(validate(d), std::invalid_argument);
}

// Collects what the other participant announces in discovery: its real locators.
class Announced : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status != rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) return;
    std::lock_guard<std::mutex> lk(m);
    for (const auto& l : info.info.metatraffic_locators.unicast) meta_unicast.push_back(l);
    for (const auto& l : info.info.metatraffic_locators.multicast) multicast.push_back(l);
    for (const auto& l : info.info.default_locators.unicast) user_unicast.push_back(l);
    for (const auto& l : info.info.default_locators.multicast) multicast.push_back(l);
    found = true;
    cv.notify_all();
  }
  std::mutex m;
  std::condition_variable cv;
  bool found = false;
  std::vector<rtps::Locator_t> meta_unicast, user_unicast, multicast;
};

TEST(DdsConfig, AnnouncedLocatorsAreLoopbackOrSharedMemoryOnly) {
  DdsConfig cfg;
  cfg.domain_id = test::private_domain();
  auto* f = fdds::DomainParticipantFactory::get_instance();
  Announced seen;
  fdds::DomainParticipant* a =
      f->create_participant(cfg.domain_id, participant_qos(cfg, "a"), &seen);
  fdds::DomainParticipant* b = f->create_participant(cfg.domain_id, participant_qos(cfg, "b"));
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  {
    std::unique_lock<std::mutex> lk(seen.m);
    EXPECT_TRUE(seen.cv.wait_for(lk, std::chrono::seconds(10), [&] { return seen.found; }));
    EXPECT_TRUE(seen.multicast.empty());
    ASSERT_FALSE(seen.meta_unicast.empty());
    for (const auto& l : seen.meta_unicast) {
      EXPECT_TRUE(is_loopback_udp(l) || l.kind == LOCATOR_KIND_SHM) << l;
      EXPECT_NE(l.port, 0u) << l;
    }
    ASSERT_FALSE(seen.user_unicast.empty());
    int shm = 0;
    for (const auto& l : seen.user_unicast) {
      EXPECT_TRUE(is_loopback_udp(l) || l.kind == LOCATOR_KIND_SHM) << l;
      shm += l.kind == LOCATOR_KIND_SHM;
    }
    EXPECT_GE(shm, 1);  // user data can go through shared memory
  }
  EXPECT_EQ(f->delete_participant(b), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(f->delete_participant(a), ReturnCode_t::RETCODE_OK);
}

}  // namespace
}  // namespace gnc::dds
