// The bridge node of a launch with guidance.target: leon2-qemu: the guest of
// guest_command_from_env() started from the images of guest_image_dir(), the options from the
// environment (bridge_node.hpp), link statistics written to OUT_DIR/leon2_link.json.
// With the online update on the guest (guest_runs_update) the scenario's prepared catalog file
// is the native node's (nodes::prepared_catalog: the launcher resolved `auto`); bare
// metal gets it with the image: QEMU's generic loader puts the file at kCatalogAddress, in
// kCatalogRamMiB MiB of RAM added above the image's 64 MiB (-m 128M), which the run-time never
// touches; user mode and native guests get it over the link (CatalogChunk frames).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::bridge {

constexpr const char* kLinkStatsFile = "leon2_link.json";
constexpr std::uint32_t kCatalogAddress = 0x44000000u;  // RAM base 0x40000000 + 64 MiB
constexpr std::uint32_t kCatalogRamMiB = 64;

std::unique_ptr<nodes::Node> make_bridge_node(const scenario::Scenario& s, bus::Bus& bus, const std::string& out_dir);

// Throws std::runtime_error (missing QEMU with its package, missing image with how to build it)
// before anything is started.
void check_bridge_prerequisites();

}  // namespace gnc::bridge
