// The nodes a scenario's launch consists of, and the node classes by id.
#pragma once

#include <memory>
#include <set>

#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

// The four native nodes (environment, navigation, trajectory update, drag tracking).
std::set<msg::NodeId> launch_nodes(const scenario::Scenario& s);

// Constructs the node class `id` on `bus` (handlers registered; call start() when the bus is
// ready). Throws std::invalid_argument for a node that has no class here.
std::unique_ptr<Node> make_node(msg::NodeId id, const scenario::Scenario& s, bus::Bus& bus);

}  // namespace gnc::nodes
