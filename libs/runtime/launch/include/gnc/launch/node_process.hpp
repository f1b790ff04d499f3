// The body of a node executable (gnc-environment, gnc-navigation, ...):
//   NODE --scenario FILE --domain ID --out DIR [--catalog FILE] [--recording] [--external ROLE]...
// loads and validates the scenario (with --catalog, the prepared catalog file the launcher
// resolved for the scenario's `auto`: a node never prepares one; with --external, the roles the
// user's own processes play, added to guidance.external as gnc launch --external does), creates the node class over a DdsBus on the domain, waits
// until its endpoints are matched with the other nodes of the launch (topology.hpp; with
// --recording also every writer with the launcher's recorder), reports
// Ready, and dispatches messages until the run ends. The environment writes DIR/trajectory.csv
// and DIR/summary.json.
// Exit codes: 0 completed run, 1 failed run, 2 bad input, 3 an input did not arrive within
// transport.timeout_s (the message names what the node waited for).
// Fault injection for tests: GNC_FAULT=kill:<node name>@<N> (or stop:...) makes that node
// SIGKILL (SIGSTOP) itself after dispatching N messages.
// make builds the node class (each executable names its own, so that it links only the node it
// runs; gnc-bridge: the LEON2 bridge in the drag-tracking node's role); it gets the --out folder.
// A node that reports failure() while running ends the process with exit 1 at once. finish gives
// the exit code of a run that ended (the environment writes its outputs there); without it, 0
// unless the node reports failure().
#pragma once

#include <memory>
#include <string>

#include "gnc/bus/bus.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::launch {

using NodeMaker = std::unique_ptr<nodes::Node> (*)(const scenario::Scenario&, bus::Bus&, const std::string& out_dir);

using NodeFinish = int (*)(const nodes::Node&, const std::string& out_dir);

int node_process_main(msg::NodeId id, int argc, char** argv, NodeMaker make, NodeFinish finish = nullptr);

}  // namespace gnc::launch
