// The bridge node of a launch with guidance.target: leon2-qemu: the guest of
// guest_command_from_env() started from the images of guest_image_dir(), the options from the
// environment (bridge_node.hpp), link statistics written to OUT_DIR/leon2_link.json.
#pragma once

#include <memory>
#include <string>

#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::bridge {

constexpr const char* kLinkStatsFile = "leon2_link.json";

std::unique_ptr<nodes::Node> make_bridge_node(const scenario::Scenario& s, bus::Bus& bus, const std::string& out_dir);

// Throws std::runtime_error (missing QEMU with its package, missing image with how to build it)
// before anything is started.
void check_bridge_prerequisites();

}  // namespace gnc::bridge
