#include "stand_ins.hpp"

#include "gnc/nodes/topology.hpp"

namespace gnc::replay::detail {

msg::NodeId publisher_of(const msg::Message& m) {
  if (const auto* s = std::get_if<msg::NodeStatus>(&m)) return s->node;
  return *nodes::publishers(msg::topic_of(m)).begin();
}

StandIns::StandIns(const dds::DdsConfig& cfg, const std::set<msg::NodeId>& launch, const std::set<msg::NodeId>& live,
                   std::function<void(const msg::Message&)> on_output, const IdentityOf& identity_of)
    : live_(live) {
  auto faces_live = [&](const std::set<msg::NodeId>& nodes) {
    for (msg::NodeId n : nodes)
      if (live.count(n)) return true;
    return false;
  };
  std::vector<bool> collected(msg::kTopicCount, false);
  auto shared = std::make_shared<std::function<void(const msg::Message&)>>(std::move(on_output));
  for (msg::NodeId x : launch) {
    if (live.count(x)) continue;
    dds::DdsConfig c = cfg;
    if (identity_of) c.security = identity_of(x);
    auto bus = std::make_unique<dds::DdsBus>(c, std::string("gnc-replay-") + msg::node_name(x));
    for (int i = 0; i < msg::kTopicCount; ++i) {
      const auto t = static_cast<msg::Topic>(i);
      const bool writes = nodes::publishers(t).count(x) && faces_live(nodes::subscribers(t));
      const bool reads = nodes::subscribers(t).count(x) && faces_live(nodes::publishers(t));
      if (writes) bus->advertise(t);
      if (reads) {
        // One stand-in collects each topic; the others hold a reader only for matching.
        if (collected[i]) {
          bus->subscribe(t, [](const msg::Message&) {});
        } else {
          collected[i] = true;
          bus->subscribe(t, [shared, this](const msg::Message& m) {
            if (live_.count(publisher_of(m))) (*shared)(m);
          });
        }
      }
      if (writes || reads) facing_[x].push_back(t);
    }
    buses_[x] = std::move(bus);
  }
}

std::string StandIns::wait_matched(double timeout_s) {
  for (auto& [x, bus] : buses_)
    if (!facing_[x].empty() && !bus->wait_matched(facing_[x], 1, timeout_s)) return msg::node_name(x);
  return {};
}

bool StandIns::publish(const msg::Message& m) {
  const auto it = buses_.find(publisher_of(m));
  if (it == buses_.end()) return false;
  it->second->publish(m);
  return true;
}

bool StandIns::poll(double timeout_s) {
  bool any = false;
  for (auto& [x, bus] : buses_)
    while (bus->poll(0.0)) any = true;
  if (!any && timeout_s > 0.0 && !buses_.empty()) any = buses_.begin()->second->poll(timeout_s);
  return any;
}

}  // namespace gnc::replay::detail
