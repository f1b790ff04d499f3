#include "gnc/nodes/topology.hpp"

#include <array>

namespace gnc::nodes {

namespace {
using msg::NodeId;
using msg::Topic;
constexpr NodeId kEnv = NodeId::Environment, kNav = NodeId::Navigation, kTraj = NodeId::TrajectoryUpdate,
                 kTrack = NodeId::DragTracking;

struct Row {
  std::set<NodeId> pub, sub;
};

const std::array<Row, msg::kTopicCount>& table() {
  static const std::array<Row, msg::kTopicCount> t = {{
      /* Tick */ {{kEnv}, {kTrack}},
      /* TruthState */ {{kEnv}, {kNav}},
      /* ImuSample */ {{kEnv}, {kNav}},
      /* NavEstimate */ {{kNav}, {kEnv, kTraj, kTrack}},
      /* ReferenceTrajectory */ {{kTraj}, {kEnv, kTrack}},  // the environment counts the update verdicts
      /* BankCommand */ {{kTrack}, {kEnv}},
      /* NodeStatus */ {{kEnv, kNav, kTraj, kTrack}, {kEnv}},
      /* RunResult */ {{kEnv}, {kNav, kTraj, kTrack}},
  }};
  return t;
}
}  // namespace

const std::set<NodeId>& publishers(Topic t) { return table()[static_cast<int>(t)].pub; }
const std::set<NodeId>& subscribers(Topic t) { return table()[static_cast<int>(t)].sub; }

std::vector<EndpointNeed> endpoint_needs(NodeId node, const std::set<NodeId>& launch, bool recording) {
  std::vector<EndpointNeed> needs;
  for (int i = 0; i < msg::kTopicCount; ++i) {
    const Topic t = static_cast<Topic>(i);
    auto others = [&](const std::set<NodeId>& s) {
      int n = 0;
      for (NodeId o : s) n += (o != node && launch.count(o)) ? 1 : 0;
      return n;
    };
    if (publishers(t).count(node)) {
      const int n = others(subscribers(t)) + (recording ? 1 : 0);
      if (n > 0) needs.push_back({t, n, true});
    }
    if (subscribers(t).count(node)) {
      const int n = others(publishers(t));
      if (n > 0) needs.push_back({t, n, false});
    }
  }
  return needs;
}

}  // namespace gnc::nodes
