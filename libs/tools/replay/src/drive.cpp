#include "gnc/replay/drive.hpp"

#include <map>
#include <memory>
#include <stdexcept>

#include "dds_harness.hpp"
#include "gnc/nodes/topology.hpp"
#include "gnc/replay/message_fields.hpp"
#include "in_process_harness.hpp"

namespace gnc::replay {

bool is_output(msg::NodeId id, const msg::Message& m) {
  if (!nodes::publishers(msg::topic_of(m)).count(id)) return false;
  if (const auto* s = std::get_if<msg::NodeStatus>(&m)) return s->node == id;
  return true;
}

bool is_input(msg::NodeId id, const msg::Message& m) {
  return nodes::subscribers(msg::topic_of(m)).count(id) && !is_output(id, m);
}

msg::NodeId drivable_node(const std::string& name) {
  for (msg::NodeId id : {msg::NodeId::Navigation, msg::NodeId::TrajectoryUpdate, msg::NodeId::DragTracking}) {
    std::string dashed = msg::node_name(id);
    for (char& c : dashed)
      if (c == '_') c = '-';
    if (name == msg::node_name(id) || name == dashed) return id;
  }
  throw std::invalid_argument("--drive: '" + name +
                              "' cannot be driven (navigation, trajectory-update or drag-tracking; the "
                              "environment owns the clock)");
}

DriveResult drive(const Recording& rec, const scenario::Scenario& s, const DriveOptions& o) {
  if (o.node == msg::NodeId::Environment || o.node == msg::NodeId::Bridge)
    throw std::invalid_argument(std::string("--drive: the ") + msg::node_name(o.node) + " node cannot be driven");
  struct Group {
    std::vector<const msg::Message*> inputs;
    std::size_t outputs = 0;
  };
  std::map<std::int64_t, Group> groups;
  std::vector<msg::Message> recorded;
  DriveResult r;
  for (const RecordedMessage& m : rec.messages) {
    if (is_output(o.node, m.value)) {
      recorded.push_back(m.value);
      ++groups[tick_group(m.value)].outputs;
    } else if (is_input(o.node, m.value)) {
      groups[tick_group(m.value)].inputs.push_back(&m.value);
      ++r.inputs;
    }
  }
  std::unique_ptr<detail::NodeHarness> h;
  if (o.transport == Transport::InProcess)
    h = std::make_unique<detail::InProcessHarness>(o.node, s);
  else
    h = std::make_unique<detail::DdsHarness>(o.node, s, o.scenario_path, o.bin_dir, o.work_dir);
  const double timeout_s = s.transport.timeout_s;
  h->start();
  std::size_t expected = 0;
  for (const auto& [tick, g] : groups) {
    for (const msg::Message* m : g.inputs) h->feed(*m);
    expected += g.outputs;
    if (tick != kStartGroup && tick != kEndGroup) ++r.ticks;
    if (!h->settle(expected, timeout_s)) {
      r.failure = h->failure();
      break;
    }
  }
  const std::string end = h->finish(timeout_s);
  if (r.failure.empty()) r.failure = end;
  r.comparison = compare_outputs(recorded, h->outputs());
  return r;
}

}  // namespace gnc::replay
