// The body of a node executable (gnc-environment, gnc-navigation, ...):
//   NODE --scenario FILE --domain ID --out DIR [--recording]
// loads and validates the scenario, creates the node class over a DdsBus on the domain, waits
// until its endpoints are matched with the other nodes of the launch (topology.hpp; with
// --recording also every writer with the launcher's recorder), reports
// Ready, and dispatches messages until the run ends. The environment writes DIR/trajectory.csv
// and DIR/summary.json.
// Exit codes: 0 completed run, 1 failed run, 2 bad input, 3 an input did not arrive within
// transport.timeout_s (the message names what the node waited for).
// Fault injection for tests: GNC_FAULT=kill:<node name>@<N> (or stop:...) makes that node
// SIGKILL (SIGSTOP) itself after dispatching N messages.
#pragma once

#include "gnc/msg/messages.hpp"

namespace gnc::launch {

int node_process_main(msg::NodeId id, int argc, char** argv);

}  // namespace gnc::launch
