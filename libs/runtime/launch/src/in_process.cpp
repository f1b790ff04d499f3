#include "gnc/launch/in_process.hpp"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

#include "gnc/bridge/bridge_factory.hpp"
#include "gnc/bridge/bridge_node.hpp"
#include "gnc/bus/in_process_bus.hpp"
#include "gnc/launch/process_roles.hpp"
#include "gnc/nodes/environment_node.hpp"
#include "gnc/nodes/node_factory.hpp"
#include "gnc/recorder/bus_tap.hpp"
#include "gnc/recorder/topic_selection.hpp"

namespace gnc::launch {

InProcessRun run_in_process(const scenario::Scenario& s, recorder::McapSink* record) {
  const auto t0 = std::chrono::steady_clock::now();
  bus::InProcessBus bus;
  if (record) recorder::tap_bus(bus, *record, recorder::select_topics({}, ""));
  std::vector<std::unique_ptr<nodes::Node>> all;
  const bool leon2 = s.guidance.target == scenario::GuidanceTarget::Leon2Qemu;
  for (const auto& p : launch_processes(s))  // the bridge may also play the trajectory-update role
    all.push_back(leon2 && p.first == msg::NodeId::DragTracking ? bridge::make_bridge_node(s, bus, "")
                                                                : nodes::make_node(p.first, s, bus));
  for (const auto& n : all) n->start();  // in node-id order: environment first
  bus.run();
  const auto& env = static_cast<const nodes::EnvironmentNode&>(*all.front());
  if (!env.finished()) throw std::runtime_error("in-process run stalled: environment waits for " + env.waiting_for());
  InProcessRun r;
  r.summary = env.summary();
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.trajectory_csv = env.log().csv();
  r.summary_json = nodes::summary_json(r.summary);
  for (const auto& n : all)
    if (const auto* b = dynamic_cast<const bridge::BridgeNode*>(n.get())) r.leon2_link_json = bridge::to_json(b->stats());
  return r;
}

}  // namespace gnc::launch
