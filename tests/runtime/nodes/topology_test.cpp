#include "gnc/nodes/topology.hpp"

#include <gtest/gtest.h>

using namespace gnc;
using msg::NodeId;
using msg::Topic;

namespace {
const std::set<NodeId> kAll = {NodeId::Environment, NodeId::Navigation, NodeId::TrajectoryUpdate, NodeId::DragTracking};

int need(NodeId n, Topic t, bool writer) {
  for (const auto& e : nodes::endpoint_needs(n, kAll))
    if (e.topic == t && e.writer == writer) return e.remote;
  return 0;
}
}  // namespace

// The navigation estimate goes to three nodes: its writer waits for three readers; the
// environment's status reader waits for the three other nodes' writers.
TEST(Topology, EndpointNeedsOfTheFourNodeLaunch) {
  EXPECT_EQ(need(NodeId::Navigation, Topic::NavEstimate, true), 3);
  EXPECT_EQ(need(NodeId::Environment, Topic::NodeStatus, false), 3);
  EXPECT_EQ(need(NodeId::DragTracking, Topic::ReferenceTrajectory, false), 1);
  EXPECT_EQ(need(NodeId::Environment, Topic::NodeStatus, true), 0);  // nobody else reads it
  EXPECT_EQ(need(NodeId::DragTracking, Topic::Tick, false), 1);
}

// Every subscription of every node is served by some publisher of the launch, and vice versa:
// the table has no dangling topic.
TEST(Topology, EveryTopicHasBothSides) {
  for (int i = 0; i < msg::kTopicCount; ++i) {
    const Topic t = static_cast<Topic>(i);
    EXPECT_FALSE(nodes::publishers(t).empty()) << msg::topic_name(t);
    EXPECT_FALSE(nodes::subscribers(t).empty()) << msg::topic_name(t);
  }
}
