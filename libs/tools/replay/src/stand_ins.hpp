// Internal: DDS participants that stand in for the nodes of a launch that are not running live:
// one DdsBus per such node, holding exactly that node's endpoints that face the live nodes
// (topology.hpp), so a live node process sees the remote endpoints its discovery gating
// (nodes::endpoint_needs) counts, and the live nodes' outputs are collected once each.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "gnc/dds/dds_bus.hpp"

namespace gnc::replay::detail {

// The DDS-Security identity a stand-in joins with (nullopt: none; the stand-in of node x plays x).
using IdentityOf = std::function<std::optional<dds::SecurityFiles>(msg::NodeId)>;

class StandIns {
 public:
  // on_output receives every sample a live node publishes (once, whichever stand-in took it).
  StandIns(const dds::DdsConfig& cfg, const std::set<msg::NodeId>& launch, const std::set<msg::NodeId>& live,
           std::function<void(const msg::Message&)> on_output, const IdentityOf& identity_of = {});
  // Waits until every stand-in endpoint is matched with at least one live endpoint; on timeout
  // returns the name of a stand-in that is not (empty: all matched).
  std::string wait_matched(double timeout_s);
  // Publishes m from the stand-in of its publisher (NodeStatus: of m.node). False when that
  // publisher is live or not part of the launch (nothing is sent).
  bool publish(const msg::Message& m);
  // Dispatches whatever has arrived; waits up to timeout_s for the first sample. True if any.
  bool poll(double timeout_s);

 private:
  std::set<msg::NodeId> live_;
  std::map<msg::NodeId, std::unique_ptr<dds::DdsBus>> buses_;
  std::map<msg::NodeId, std::vector<msg::Topic>> facing_;
};

// The node that publishes m in a launch (NodeStatus: m.node; others: the topic's publisher).
msg::NodeId publisher_of(const msg::Message& m);

}  // namespace gnc::replay::detail
