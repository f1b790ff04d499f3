#include "gnc/nodes/drag_tracking_node.hpp"

#include "gnc/models/constants.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::nodes {

DragTrackingNode::DragTrackingNode(const scenario::Scenario& s, bus::Bus& bus)
    : scenario_(s),
      bus_(bus),
      tracker_(make_tracker_config(s), make_guidance_model(s)),
      every_ticks_(scenario::tracking_every_ticks(s)),
      open_loop_(s.guidance.trajectory_update.mode == scenario::UpdateMode::OpenLoop) {
  bus_.subscribe(msg::Topic::Tick, [this](const msg::Message& m) {
    const auto& t = std::get<msg::Tick>(m);
    if (t.final) finished_ = true;
    if (t.tick_number == next_tick_ && !t.final) tick_ = t;
    try_command();
  });
  bus_.subscribe(msg::Topic::NavEstimate, [this](const msg::Message& m) {
    const auto& n = std::get<msg::NavEstimate>(m);
    if (n.tick == next_tick_) nav_ = n;
    try_command();
  });
  bus_.subscribe(msg::Topic::ReferenceTrajectory, [this](const msg::Message& m) {
    const auto& r = std::get<msg::ReferenceTrajectory>(m);
    references_.emplace(r.seq, r);
    try_command();
  });
  bus_.subscribe(msg::Topic::RunResult, [this](const msg::Message&) { finished_ = true; });
}

void DragTrackingNode::start() { bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, 0, ""}); }

const msg::ReferenceTrajectory* DragTrackingNode::reference_for(uint32_t tick, uint32_t refs_published) const {
  const msg::ReferenceTrajectory* best = nullptr;
  for (const auto& [seq, r] : references_) {
    if (seq > refs_published) break;  // not yet announced by the clock: ignore (determinism)
    if (r.valid && r.valid_from_tick <= tick) best = &r;
  }
  return best;
}

void DragTrackingNode::try_command() {
  if (!tick_ || !nav_) return;
  // All references announced for this tick must be here (keys are 1..n).
  if (tick_->refs_published > 0 &&
      (references_.empty() || references_.rbegin()->first < tick_->refs_published ||
       references_.size() < tick_->refs_published))
    return;
  const uint32_t k = tick_->tick_number;
  msg::BankCommand c;
  if (k % every_ticks_ != 0) {
    c = held_;
  } else if (open_loop_) {
    c.bank_cmd_rad = scenario::open_loop_bank_deg(scenario_.guidance.open_loop, nav_->time_s) * models::kDegToRad;
  } else {
    const msg::ReferenceTrajectory* ref = reference_for(k, tick_->refs_published);
    if (ref && ref->seq != active_seq_) {
      tracker_.set_reference(*ref);
      active_seq_ = ref->seq;
    }
    c = tracker_.step(*nav_);
  }
  c.tick = k;
  c.time_s = tick_->time_s;
  held_ = c;
  tick_.reset();
  nav_.reset();
  ++next_tick_;
  bus_.publish(c);
}

std::string DragTrackingNode::waiting_for() const {
  std::string what;
  if (!tick_) what = "Tick from environment";
  if (!nav_) what += std::string(what.empty() ? "" : ", ") + "NavEstimate from navigation";
  if (tick_ && nav_) what = "ReferenceTrajectory up to seq " + std::to_string(tick_->refs_published) + " from trajectory_update";
  return what + " for tick " + std::to_string(next_tick_);
}

}  // namespace gnc::nodes
