#include "gnc/nodes/topology.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "gnc/bus/in_process_bus.hpp"
#include "gnc/nodes/node_factory.hpp"
#include "gnc/scenario/load.hpp"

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

namespace {
// A bus of one node over a shared InProcessBus that records the topics the node uses.
struct SpyBus final : bus::Bus {
  SpyBus(bus::InProcessBus& b) : inner(b) {}
  void publish(const msg::Message& m) override {
    published.insert(msg::topic_of(m));
    inner.publish(m);
  }
  void subscribe(Topic t, bus::Handler h) override {
    subscribed.insert(t);
    inner.subscribe(t, std::move(h));
  }
  bus::InProcessBus& inner;
  std::set<Topic> published, subscribed;
};

std::set<Topic> table_topics(NodeId n, const std::set<NodeId>& (*who)(Topic)) {
  std::set<Topic> out;
  for (int i = 0; i < msg::kTopicCount; ++i)
    if (who(static_cast<Topic>(i)).count(n)) out.insert(static_cast<Topic>(i));
  return out;
}
}  // namespace

// The DDS-Security permissions are derived from the table, so it must name every topic a node
// class subscribes to and publishes during a whole run (the nominal scenario: every node).
TEST(Topology, TheTableIsWhatTheNodeClassesDo) {
  const scenario::Scenario s = scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml");
  bus::InProcessBus shared;
  std::vector<std::unique_ptr<SpyBus>> spies;
  std::vector<std::unique_ptr<nodes::Node>> all;
  for (NodeId n : kAll) {
    spies.push_back(std::make_unique<SpyBus>(shared));
    all.push_back(nodes::make_node(n, s, *spies.back()));
  }
  for (const auto& n : all) n->start();
  shared.run();
  ASSERT_TRUE(all.front()->finished());
  std::size_t i = 0;
  for (NodeId n : kAll) {
    EXPECT_EQ(spies[i]->subscribed, table_topics(n, &nodes::subscribers)) << msg::node_name(n);
    EXPECT_EQ(spies[i]->published, table_topics(n, &nodes::publishers)) << msg::node_name(n);
    ++i;
  }
}
