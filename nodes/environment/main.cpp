// gnc-environment: the environment node over Fast DDS (started by gnc launch; see gnc/launch/node_process.hpp).
#include "gnc/launch/node_process.hpp"

int main(int argc, char** argv) { return gnc::launch::node_process_main(gnc::msg::NodeId::Environment, argc, argv); }
