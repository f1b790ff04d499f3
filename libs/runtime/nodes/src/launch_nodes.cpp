// launch_nodes apart from make_node: the launcher and every node process ask which nodes a
// launch has, and a node executable that links this does not link every node class.
#include "gnc/nodes/node_factory.hpp"

namespace gnc::nodes {

std::set<msg::NodeId> launch_nodes(const scenario::Scenario&) {
  return {msg::NodeId::Environment, msg::NodeId::Navigation, msg::NodeId::TrajectoryUpdate,
          msg::NodeId::DragTracking};
}

}  // namespace gnc::nodes
