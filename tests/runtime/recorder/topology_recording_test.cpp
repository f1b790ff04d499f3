// endpoint_needs with a recorder: every writer of a node needs exactly one more remote reader
// (also a writer nobody else reads), readers need nothing more.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "gnc/nodes/topology.hpp"

using namespace gnc;

TEST(TopologyRecording, EveryWriterWaitsForTheRecorder) {
  const std::set<msg::NodeId> all = {msg::NodeId::Environment, msg::NodeId::Navigation,
                                     msg::NodeId::TrajectoryUpdate, msg::NodeId::DragTracking};
  for (msg::NodeId n : all) {
    using Key = std::pair<int, bool>;  // topic, writer
    std::map<Key, int> plain, rec;
    for (const auto& e : nodes::endpoint_needs(n, all)) plain[{static_cast<int>(e.topic), e.writer}] = e.remote;
    for (const auto& e : nodes::endpoint_needs(n, all, true)) rec[{static_cast<int>(e.topic), e.writer}] = e.remote;
    for (int t = 0; t < msg::kTopicCount; ++t) {
      const bool writes = nodes::publishers(static_cast<msg::Topic>(t)).count(n) > 0;
      EXPECT_EQ(rec.count(Key{t, true}), writes ? 1u : 0u) << msg::node_name(n) << " " << t;
      const Key w{t, true}, r{t, false};
      if (writes) {
        EXPECT_EQ(rec[w], (plain.count(w) ? plain[w] : 0) + 1);
      }
      if (plain.count(r)) {
        EXPECT_EQ(rec[r], plain[r]);
      }
      EXPECT_EQ(rec.count(r), plain.count(r));
    }
  }
  // The environment alone (no other node of the launch): its writers wait for the recorder only.
  for (const auto& e : nodes::endpoint_needs(msg::NodeId::Environment, {msg::NodeId::Environment}, true)) {
    EXPECT_TRUE(e.writer);
    EXPECT_EQ(e.remote, 1);
  }
}
