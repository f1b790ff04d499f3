#include "gnc/bridge/bridge_factory.hpp"

#include <filesystem>

#include "gnc/bridge/bridge_node.hpp"
#include "gnc/bridge/guest_image.hpp"

namespace gnc::bridge {

std::unique_ptr<nodes::Node> make_bridge_node(const scenario::Scenario& s, bus::Bus& bus, const std::string& out_dir) {
  BridgeOptions o = bridge_options_from_env(s);
  if (!out_dir.empty()) o.stats_path = (std::filesystem::path(out_dir) / kLinkStatsFile).string();
  return std::make_unique<BridgeNode>(s, bus, start_guest(guest_command_from_env()), o);
}

void check_bridge_prerequisites() { check_guest(guest_command_from_env()); }

}  // namespace gnc::bridge
