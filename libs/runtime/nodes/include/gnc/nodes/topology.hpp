// Who publishes and who subscribes to each topic (docs/architecture.md). A node process uses
// it to know how many remote endpoints it must have matched before it reports Ready, and the
// DDS-Security permissions of each node are derived from it (launch_security.hpp): a node
// class that used a topic the table does not give it would be refused by DDS.
#pragma once

#include <set>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::nodes {

const std::set<msg::NodeId>& publishers(msg::Topic t);
const std::set<msg::NodeId>& subscribers(msg::Topic t);

struct EndpointNeed {
  msg::Topic topic;
  int remote;  // remote endpoints to be matched
  bool writer; // true: this node's writer (remote readers); false: its reader (remote writers)
};

// What `node` must have matched before it is Ready, among the nodes of `launch`. recording: a
// recorder (no NodeId, a reader of every topic, writer of none) takes part, so every writer of
// `node` needs one more remote reader: nothing is published before the recorder is matched.
std::vector<EndpointNeed> endpoint_needs(msg::NodeId node, const std::set<msg::NodeId>& launch,
                                         bool recording = false);

}  // namespace gnc::nodes
