// `gnc replay FILE --drive NODE --compare`: a fresh instance of one node (navigation,
// trajectory_update or drag_tracking; the environment owns the clock and cannot be driven) is
// fed the recording's inputs of that node tick by tick, like the environment paces a run
// (docs/architecture.md): the inputs of tick k (tick_group), then wait until the node has
// produced as many outputs as the recording holds up to tick k, then tick k+1. Its outputs
// are compared with the recorded ones (comparison.hpp).
//   in process: the node class on an InProcessBus;
//   dds: the node executable (gnc-<node>) as a child process on a leased domain, with one
//        stand-in participant per other node of the launch holding the endpoints that face the
//        driven node, so the node's own discovery gating (topology.hpp) is met unchanged.
#pragma once

#include <cstdint>
#include <string>

#include "gnc/msg/messages.hpp"
#include "gnc/replay/comparison.hpp"
#include "gnc/replay/recording.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::replay {

enum class Transport { InProcess, Dds };

struct DriveOptions {
  msg::NodeId node = msg::NodeId::DragTracking;
  Transport transport = Transport::InProcess;
  std::string scenario_path;  // dds: the scenario file the node process loads
  std::string bin_dir;        // dds: the folder of gnc-<node>
  std::string work_dir;       // dds: the node's --out folder and log
};

struct DriveResult {
  Comparison comparison;
  std::uint64_t inputs = 0;   // recorded samples fed to the node
  std::uint64_t ticks = 0;    // tick groups paced
  std::string failure;        // the node failed, died or stalled (empty: ran to the end)
};

// Whether m is an input (a topic the node subscribes to) or an output of node `id`.
bool is_input(msg::NodeId id, const msg::Message& m);
bool is_output(msg::NodeId id, const msg::Message& m);

// Throws std::invalid_argument for a node that cannot be driven.
DriveResult drive(const Recording& rec, const scenario::Scenario& s, const DriveOptions& o);

// "navigation" -> NodeId::Navigation (also "trajectory-update", "drag-tracking"); throws
// std::invalid_argument listing the drivable nodes.
msg::NodeId drivable_node(const std::string& name);

}  // namespace gnc::replay
