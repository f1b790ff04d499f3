// The node processes of a launch and the roles each plays (docs/architecture.md, docs/leon2.md):
// one process per node of nodes::launch_nodes, except that when the LEON2 guest runs the online
// update (bridge::guest_runs_update: target leon2-qemu, mode sensitivity) the bridge process, in
// the drag-tracking node's place, also plays the trajectory-update role and no trajectory-update
// process is started. The environment keeps every node as its peer (it waits for the statuses
// of both roles, which the bridge publishes), so it is unchanged.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "gnc/dds/launch_identity.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/nodes/topology.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::launch {

// The processes (by the node id they are started as) and their roles, the user's own
// (guidance.external) included.
std::vector<std::pair<msg::NodeId, std::set<msg::NodeId>>> launch_processes(const scenario::Scenario& s);

msg::NodeId role_node(scenario::ExternalRole r);
// The roles of guidance.external, as node ids.
std::set<msg::NodeId> external_roles(const scenario::Scenario& s);
// The processes the launcher starts: launch_processes without the external ones.
std::vector<msg::NodeId> started_processes(const scenario::Scenario& s);

// The roles of the process started as `process` (empty when the launch has no such process).
std::set<msg::NodeId> process_roles(msg::NodeId process, const scenario::Scenario& s);

// The launch membership of a participant of the launch: a node process (its roles) or a tool
// taking part (the launcher's recorder: no roles); topics are admitted from the roles that
// publish them (nodes::publishers), matched readers counted from the roles that read them; the
// external roles of s are admitted to a claimant (authenticated, unless transport.security is off).
dds::LaunchMembership launch_membership(const dds::LaunchKey& key, const std::string& process,
                                        const std::set<msg::NodeId>& roles, const scenario::Scenario& s);

// What the process started as `process` must have matched before it is Ready: for every topic
// one of its roles writes, a reader in every other process with a role that reads it (plus the
// recorder's); for every topic one of its roles reads, a writer in every other process with a
// role that writes it (as nodes::endpoint_needs, counted per process instead of per node).
std::vector<nodes::EndpointNeed> process_endpoint_needs(msg::NodeId process, const scenario::Scenario& s,
                                                        bool recording);

}  // namespace gnc::launch
