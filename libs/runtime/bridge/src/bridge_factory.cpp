#include "gnc/bridge/bridge_factory.hpp"

#include <filesystem>

#include "gnc/bridge/bridge_node.hpp"
#include "gnc/bridge/guest_image.hpp"
#include "gnc/nodes/shared_catalog.hpp"

namespace gnc::bridge {

std::unique_ptr<nodes::Node> make_bridge_node(const scenario::Scenario& s, bus::Bus& bus, const std::string& out_dir) {
  BridgeOptions o = bridge_options_from_env(s);
  if (!out_dir.empty()) o.stats_path = (std::filesystem::path(out_dir) / kLinkStatsFile).string();
  GuestCommand cmd = guest_command_from_env();
  if (guest_runs_update(s) && s.guidance.trajectory_update.mode == scenario::UpdateMode::Sensitivity) {
    // The scenario's prepared catalog, as the native node's.
    o.catalog_file = nodes::prepared_catalog(s).string();
    if (cmd.mode == GuestMode::Bare) {  // with the image: QEMU's loader puts it above the image's 64 MiB
      const std::uintmax_t bytes = std::filesystem::file_size(o.catalog_file);
      if (bytes > (std::uintmax_t{kCatalogRamMiB} << 20))
        throw std::runtime_error("leon2 bridge: the catalog " + o.catalog_file + " (" + std::to_string(bytes) +
                                 " bytes) exceeds the " + std::to_string(kCatalogRamMiB) + " MiB of guest RAM given to it");
      cmd.ram_mb = 64 + kCatalogRamMiB;
      cmd.load_file = o.catalog_file;
      cmd.load_address = kCatalogAddress;
      o.catalog_source = wire::CatalogSource::Memory;
      o.catalog_address = kCatalogAddress;
    }
  }
  return std::make_unique<BridgeNode>(s, bus, start_guest(cmd), o);
}

void check_bridge_prerequisites() { check_guest(guest_command_from_env()); }

}  // namespace gnc::bridge
