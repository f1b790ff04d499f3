// Two DdsBus instances in separate processes (the test and gnc_dds_test_peer) on a private
// domain.
#include <gtest/gtest.h>

#include "exchange.hpp"
#include "samples.hpp"

namespace gnc::dds {
namespace {

DdsConfig config(int domain) {
  DdsConfig c;
  c.domain_id = domain;
  c.timeout_s = 20.0;
  return c;
}

TEST(DdsBusTwoProcess, EveryTopicBothDirectionsAllFieldsEqual) {
  const int d = test::private_domain();
  const int peer = test::spawn_peer({"exchange", std::to_string(d)});
  std::string error;
  {
    DdsBus bus(config(d), "test");
    error = test::exchange_all_topics(bus, 1, 2, 20.0);
  }
  EXPECT_EQ(error, "");
  EXPECT_EQ(test::wait_child(peer, 30.0), 0);
}

TEST(DdsBusTwoProcess, LargeReferenceTrajectoriesCrossProcesses) {
  // 10000 points: 880 kB per reference, above the 64 kB datagram limit and the 512 kB
  // shared-memory segment: Fast DDS must fragment and reassemble.
  const int d = test::private_domain();
  const int peer = test::spawn_peer({"exchange", std::to_string(d), "10000"});
  std::string error;
  {
    DdsBus bus(config(d), "test");
    error = test::exchange_all_topics(bus, 1, 2, 20.0, 10000);
  }
  EXPECT_EQ(error, "");
  EXPECT_EQ(test::wait_child(peer, 30.0), 0);
}

TEST(DdsBusTwoProcess, TwoThousandTicksNoneLostOrderKept) {
  const int n = test::kDefaultCount;
  const int d = test::private_domain();
  const int peer = test::spawn_peer({"count", std::to_string(d), std::to_string(n)});
  {
    DdsBus bus(config(d), "test");
    std::optional<msg::NodeStatus> report;
    bus.subscribe(msg::Topic::NodeStatus,
                  [&](const msg::Message& m) { report = std::get<msg::NodeStatus>(m); });
    bus.advertise(msg::Topic::Tick);
    ASSERT_TRUE(bus.wait_matched({msg::Topic::Tick}, 1, 20.0));
    for (int k = 0; k < n; ++k) bus.publish(msg::Tick{static_cast<uint32_t>(k), 0.1 * k, 0, false});
    while (!report && bus.poll(30.0)) {
    }
    ASSERT_TRUE(report.has_value());
    EXPECT_EQ(report->state, msg::NodeState::Done) << report->message;
    EXPECT_EQ(report->tick, static_cast<uint32_t>(n));
  }
  EXPECT_EQ(test::wait_child(peer, 30.0), 0);
}

TEST(DdsBusTwoProcess, EightParticipantsOnOneHostAllFindEachOther) {
  // A launch has 4-6 processes: loopback-only discovery through initial peers must cover the
  // participant ids of at least 8 processes on one domain, every pair (with Fast DDS's
  // default initial-peer range of 4, ids 4..7 never meet each other).
  const int n = 8;
  const int d = test::private_domain();
  std::vector<int> peers;
  for (int i = 1; i < n; ++i) {
    peers.push_back(
        test::spawn_peer({"mesh", std::to_string(d), std::to_string(n), std::to_string(i)}));
  }
  std::string error;
  {
    DdsBus bus(config(d), "test");
    error = test::mesh(bus, n, 0, 20.0);
  }
  EXPECT_EQ(error, "");
  for (int pid : peers) EXPECT_EQ(test::wait_child(pid, 30.0), 0);
}

}  // namespace
}  // namespace gnc::dds
