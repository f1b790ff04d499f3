// gnc-bridge: the LEON2 bridge node over Fast DDS, in the drag-tracking node's place when the
// scenario says guidance.target: leon2-qemu (started by gnc launch; gnc/bridge/bridge_node.hpp).
#include "gnc/bridge/bridge_factory.hpp"
#include "gnc/launch/node_process.hpp"

int main(int argc, char** argv) {
  return gnc::launch::node_process_main(gnc::msg::NodeId::DragTracking, argc, argv, &gnc::bridge::make_bridge_node);
}
