// gnc-environment: the environment simulation node over Fast DDS (started by gnc launch; see
// gnc/launch/node_process.hpp). It writes DIR/trajectory.csv and DIR/summary.json at the end.
#include "gnc/launch/node_process.hpp"
#include "gnc/nodes/environment_node.hpp"
#include "gnc/nodes/node_factory.hpp"

namespace {
std::unique_ptr<gnc::nodes::Node> make(const gnc::scenario::Scenario& s, gnc::bus::Bus& bus, const std::string&) {
  return gnc::nodes::make_node(gnc::msg::NodeId::Environment, s, bus);
}
int finish(const gnc::nodes::Node& node, const std::string& out_dir) {
  const auto& env = static_cast<const gnc::nodes::EnvironmentNode&>(node);
  env.write_outputs(out_dir);
  return env.result().status == gnc::msg::RunStatus::Completed ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  return gnc::launch::node_process_main(gnc::msg::NodeId::Environment, argc, argv, &make, &finish);
}
