#include "gnc/launch/process_roles.hpp"

#include "gnc/bridge/bridge_node.hpp"
#include "gnc/nodes/node_factory.hpp"

namespace gnc::launch {

std::vector<std::pair<msg::NodeId, std::set<msg::NodeId>>> launch_processes(const scenario::Scenario& s) {
  const bool shared = bridge::guest_runs_update(s);
  std::vector<std::pair<msg::NodeId, std::set<msg::NodeId>>> v;
  for (msg::NodeId id : nodes::launch_nodes(s)) {
    if (shared && id == msg::NodeId::TrajectoryUpdate) continue;
    std::set<msg::NodeId> roles{id};
    if (shared && id == msg::NodeId::DragTracking) roles.insert(msg::NodeId::TrajectoryUpdate);
    v.emplace_back(id, roles);
  }
  return v;
}

std::set<msg::NodeId> process_roles(msg::NodeId process, const scenario::Scenario& s) {
  for (const auto& [id, roles] : launch_processes(s))
    if (id == process) return roles;
  return {};
}

msg::NodeId role_node(scenario::ExternalRole r) {
  return r == scenario::ExternalRole::DragTracking ? msg::NodeId::DragTracking : msg::NodeId::TrajectoryUpdate;
}

std::set<msg::NodeId> external_roles(const scenario::Scenario& s) {
  std::set<msg::NodeId> out;
  for (scenario::ExternalRole r : s.guidance.external) out.insert(role_node(r));
  return out;
}

std::vector<msg::NodeId> started_processes(const scenario::Scenario& s) {
  const std::set<msg::NodeId> external = external_roles(s);
  std::vector<msg::NodeId> out;
  for (const auto& p : launch_processes(s))
    if (!external.count(p.first)) out.push_back(p.first);
  return out;
}

dds::LaunchMembership launch_membership(const dds::LaunchKey& key, const std::string& process,
                                        const std::set<msg::NodeId>& roles, const scenario::Scenario& s) {
  dds::LaunchMembership m{key, process, roles, {}, {}, external_roles(s),
                          s.transport.security.mode != scenario::SecurityMode::Off};
  for (int i = 0; i < msg::kTopicCount; ++i) {
    m.publishers[i] = nodes::publishers(static_cast<msg::Topic>(i));
    m.subscribers[i] = nodes::subscribers(static_cast<msg::Topic>(i));
  }
  return m;
}

std::vector<nodes::EndpointNeed> process_endpoint_needs(msg::NodeId process, const scenario::Scenario& s,
                                                        bool recording) {
  const auto processes = launch_processes(s);
  const std::set<msg::NodeId> mine = process_roles(process, s);
  auto plays = [](const std::set<msg::NodeId>& roles, const std::set<msg::NodeId>& who) {
    for (msg::NodeId r : roles)
      if (who.count(r)) return true;
    return false;
  };
  std::vector<nodes::EndpointNeed> needs;
  for (int i = 0; i < msg::kTopicCount; ++i) {
    const msg::Topic t = static_cast<msg::Topic>(i);
    auto others = [&](const std::set<msg::NodeId>& who) {
      int n = 0;
      for (const auto& [id, roles] : processes) n += (id != process && plays(roles, who)) ? 1 : 0;
      return n;
    };
    if (plays(mine, nodes::publishers(t))) {
      const int n = others(nodes::subscribers(t)) + (recording ? 1 : 0);
      if (n > 0) needs.push_back({t, n, true});
    }
    if (plays(mine, nodes::subscribers(t))) {
      const int n = others(nodes::publishers(t));
      if (n > 0) needs.push_back({t, n, false});
    }
  }
  return needs;
}

}  // namespace gnc::launch
