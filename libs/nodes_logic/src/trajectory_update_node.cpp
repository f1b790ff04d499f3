#include "gnc/nodes/trajectory_update_node.hpp"

#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::nodes {

TrajectoryUpdateNode::TrajectoryUpdateNode(const scenario::Scenario& s, bus::Bus& bus)
    : scenario_(s), bus_(bus), period_ticks_(scenario::update_period_ticks(s)), next_update_tick_(period_ticks_) {
  bus_.subscribe(msg::Topic::NavEstimate, [this](const msg::Message& m) { on_nav(std::get<msg::NavEstimate>(m)); });
  bus_.subscribe(msg::Topic::RunResult, [this](const msg::Message&) { finished_ = true; });
}

void TrajectoryUpdateNode::start() {
  if (scenario_.guidance.trajectory_update.mode == scenario::UpdateMode::Fixed) {
    design_ = design_fixed_reference(scenario_, make_tracker_config(scenario_));
    msg::ReferenceTrajectory ref = design_.reference;
    ref.seq = ++refs_published_;
    ref.computed_tick = 0;
    ref.valid_from_tick = 0;
    bus_.publish(ref);
  }
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, refs_published_, ""});
}

void TrajectoryUpdateNode::on_nav(const msg::NavEstimate& n) {
  if (n.tick != next_update_tick_) return;
  next_update_tick_ += period_ticks_;
  // Fixed and open-loop modes compute nothing new: acknowledge the update slot.
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Running, n.tick, refs_published_, ""});
}

std::string TrajectoryUpdateNode::waiting_for() const {
  return "NavEstimate from navigation for tick " + std::to_string(next_update_tick_);
}

}  // namespace gnc::nodes
