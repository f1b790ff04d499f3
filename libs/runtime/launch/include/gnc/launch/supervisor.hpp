// Starts the node executables of a launch as child processes and supervises them: a node that
// dies ends the run with a message naming it and its exit status, and so does a node whose
// heartbeat falls silent (heartbeat.hpp: stopped, e.g. by SIGSTOP); the other children are
// ended (SIGTERM and SIGCONT, then SIGKILL), and stale shared-memory files of the domain are
// removed. Children also get PR_SET_PDEATHSIG, so none outlives a killed launcher.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::launch {

struct ChildReport {
  msg::NodeId node;
  std::string executable;
  int pid = 0;
  int exit_code = -1;   // when exited normally
  int signal = 0;       // when killed by a signal
  std::string status_text() const;  // "exit 0", "killed by signal 9 (Killed)"
};

struct SupervisedRun {
  bool completed = false;  // the environment exited 0 and no node failed
  std::string message;     // why not, naming the node
  std::vector<ChildReport> children;
};

struct SuperviseOptions {
  int domain_id = 0;
  // The launch holds the domain alone (a lease), so all its shared-memory port files can be
  // removed at the end.
  bool exclusive_domain = false;
  double timeout_s = 30.0;        // transport.timeout_s: the heartbeat limits derive from it
  std::vector<std::string> env;   // NAME=VALUE added to the children's environment
  // A node's executable name instead of node_executable(id) (e.g. gnc-bridge in the
  // drag-tracking role).
  std::map<msg::NodeId, std::string> executables;
};

// bin_dir holds the node executables; args are appended to each (--scenario, --domain, --out),
// then --heartbeat-fd.
SupervisedRun supervise(const std::vector<msg::NodeId>& nodes, const std::string& bin_dir,
                        const std::vector<std::string>& args, const SuperviseOptions& o, std::ostream& err);

// gnc-environment, gnc-navigation, ...
std::string node_executable(msg::NodeId id);

}  // namespace gnc::launch
