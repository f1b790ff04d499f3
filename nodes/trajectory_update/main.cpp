// gnc-trajectory-update: the trajectory update node over Fast DDS (started by gnc launch; see gnc/launch/node_process.hpp).
#include "gnc/launch/node_process.hpp"
#include "gnc/nodes/trajectory_update_node.hpp"

namespace {
std::unique_ptr<gnc::nodes::Node> make(const gnc::scenario::Scenario& s, gnc::bus::Bus& bus, const std::string&) {
  return std::make_unique<gnc::nodes::TrajectoryUpdateNode>(s, bus);
}
}  // namespace

int main(int argc, char** argv) { return gnc::launch::node_process_main(gnc::msg::NodeId::TrajectoryUpdate, argc, argv, &make); }
