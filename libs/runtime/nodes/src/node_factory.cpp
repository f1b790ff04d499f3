#include "gnc/nodes/node_factory.hpp"

#include <stdexcept>

#include "gnc/nodes/drag_tracking_node.hpp"
#include "gnc/nodes/environment_node.hpp"
#include "gnc/nodes/navigation_node.hpp"
#include "gnc/nodes/trajectory_update_node.hpp"

namespace gnc::nodes {

std::unique_ptr<Node> make_node(msg::NodeId id, const scenario::Scenario& s, bus::Bus& bus) {
  switch (id) {
    case msg::NodeId::Environment: {
      std::set<msg::NodeId> peers = launch_nodes(s);
      peers.erase(msg::NodeId::Environment);
      return std::make_unique<EnvironmentNode>(s, bus, peers);
    }
    case msg::NodeId::Navigation: return std::make_unique<NavigationNode>(s, bus);
    case msg::NodeId::TrajectoryUpdate: return std::make_unique<TrajectoryUpdateNode>(s, bus);
    case msg::NodeId::DragTracking: return std::make_unique<DragTrackingNode>(s, bus);
    case msg::NodeId::Bridge: break;
  }
  throw std::invalid_argument(std::string("no node class for ") + msg::node_name(id));
}

}  // namespace gnc::nodes
