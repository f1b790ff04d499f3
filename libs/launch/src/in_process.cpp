#include "gnc/launch/in_process.hpp"

#include <chrono>
#include <stdexcept>

#include "gnc/bus/in_process_bus.hpp"
#include "gnc/nodes/drag_tracking_node.hpp"
#include "gnc/nodes/environment_node.hpp"
#include "gnc/nodes/navigation_node.hpp"
#include "gnc/nodes/trajectory_update_node.hpp"

namespace gnc::launch {

InProcessRun run_in_process(const scenario::Scenario& s) {
  const auto t0 = std::chrono::steady_clock::now();
  bus::InProcessBus bus;
  nodes::EnvironmentNode env(s, bus, {msg::NodeId::Navigation, msg::NodeId::TrajectoryUpdate, msg::NodeId::DragTracking});
  nodes::NavigationNode nav(s, bus);
  nodes::TrajectoryUpdateNode traj(s, bus);
  nodes::DragTrackingNode track(s, bus);
  nodes::Node* all[] = {&env, &nav, &traj, &track};
  for (nodes::Node* n : all) n->start();
  bus.run();
  if (!env.finished()) throw std::runtime_error("in-process run stalled: environment waits for " + env.waiting_for());
  InProcessRun r;
  r.summary = env.summary();
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.trajectory_csv = env.log().csv();
  r.summary_json = nodes::summary_json(r.summary);
  return r;
}

}  // namespace gnc::launch
