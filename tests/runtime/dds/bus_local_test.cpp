// DdsBus within one process: own messages delivered once, on the caller's thread, in order;
// poll timeout; matching; domains isolate.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "gnc/dds/dds_bus.hpp"
#include "samples.hpp"

namespace gnc::dds {
namespace {

DdsConfig config(int domain) {
  DdsConfig c;
  c.domain_id = domain;
  c.timeout_s = 5.0;
  return c;
}

TEST(DdsBusLocal, OwnMessagesAreDeliveredOnceInOrderOnTheCallersThread) {
  DdsBus bus(config(test::private_domain()), "local");
  std::vector<uint32_t> ticks;
  const auto caller = std::this_thread::get_id();
  bus.subscribe(msg::Topic::Tick, [&](const msg::Message& m) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    ticks.push_back(std::get<msg::Tick>(m).tick_number);
    // Publishing from a handler queues, never re-enters.
    if (ticks.size() == 1) bus.publish(msg::Tick{99, 0.0, 0, false});
  });
  for (uint32_t k = 1; k <= 3; ++k) bus.publish(msg::Tick{k, 0.1 * k, 0, false});
  EXPECT_EQ(bus.pending(), 3u);
  while (bus.poll(0.5)) {
  }
  EXPECT_EQ(ticks, (std::vector<uint32_t>{1, 2, 3, 99}));  // no copy came back through DDS
}

TEST(DdsBusLocal, PollReturnsFalseAfterTheTimeout) {
  DdsBus bus(config(test::private_domain()), "alone");
  bus.subscribe(msg::Topic::Tick, [](const msg::Message&) {});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(bus.poll(0.2));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(195));
  EXPECT_FALSE(bus.poll(0.0));
}

TEST(DdsBusLocal, WaitMatchedCountsOnlyOtherParticipants) {
  DdsBus bus(config(test::private_domain()), "alone");
  EXPECT_THROW(bus.wait_matched({msg::Topic::Tick}, 1, 0.1), std::logic_error);
  bus.advertise(msg::Topic::Tick);
  bus.subscribe(msg::Topic::Tick, [](const msg::Message&) {});  // own reader matches own writer
  EXPECT_FALSE(bus.wait_matched({msg::Topic::Tick}, 1, 0.5));
  EXPECT_EQ(bus.matched_readers(msg::Topic::Tick), 0);
  EXPECT_EQ(bus.matched_writers(msg::Topic::Tick), 0);
  EXPECT_TRUE(bus.wait_matched({msg::Topic::Tick}, 0, 0.1));
}

TEST(DdsBusLocal, BusesOnDifferentDomainsDoNotSeeEachOther) {
  const int d1 = test::private_domain(), d2 = test::private_domain();
  ASSERT_NE(d1, d2);
  DdsBus a(config(d1), "a");
  DdsBus same(config(d1), "same-domain");
  DdsBus other(config(d2), "other-domain");
  a.advertise(msg::Topic::NavEstimate);
  int same_got = 0, other_got = 0;
  same.subscribe(msg::Topic::NavEstimate, [&](const msg::Message&) { ++same_got; });
  other.subscribe(msg::Topic::NavEstimate, [&](const msg::Message&) { ++other_got; });
  ASSERT_TRUE(a.wait_matched({msg::Topic::NavEstimate}, 1, 10.0));  // the same-domain reader
  EXPECT_FALSE(other.wait_matched({msg::Topic::NavEstimate}, 1, 1.0));
  EXPECT_EQ(a.matched_readers(msg::Topic::NavEstimate), 1);
  msg::NavEstimate n;
  n.tick = 5;
  a.publish(n);
  EXPECT_TRUE(same.poll(5.0));
  EXPECT_FALSE(other.poll(1.0));
  EXPECT_EQ(same_got, 1);
  EXPECT_EQ(other_got, 0);
}

TEST(DdsBusLocal, LateJoinerGetsTransientLocalTopics) {
  const int d = test::private_domain();
  DdsBus early(config(d), "early");
  msg::ReferenceTrajectory r;
  r.seq = 1;
  r.energy_jkg = {3.0e6, 2.0e6};
  early.publish(r);
  early.publish(msg::NodeStatus{msg::NodeId::TrajectoryUpdate, msg::NodeState::Ready, 0, 1, ""});
  early.advertise(msg::Topic::Tick);
  early.publish(msg::Tick{1, 0.1, 1, false});  // volatile: not replayed
  DdsBus late(config(d), "late");
  std::vector<msg::Message> got;
  for (msg::Topic t : {msg::Topic::ReferenceTrajectory, msg::Topic::NodeStatus, msg::Topic::Tick}) {
    late.subscribe(t, [&](const msg::Message& m) { got.push_back(m); });
  }
  while (got.size() < 2 && late.poll(10.0)) {
  }
  EXPECT_FALSE(late.poll(0.5));
  ASSERT_EQ(got.size(), 2u);
  int refs = 0, statuses = 0;
  for (const msg::Message& m : got) {
    refs += std::holds_alternative<msg::ReferenceTrajectory>(m);
    statuses += std::holds_alternative<msg::NodeStatus>(m);
  }
  EXPECT_EQ(refs, 1);
  EXPECT_EQ(statuses, 1);
}

}  // namespace
}  // namespace gnc::dds
