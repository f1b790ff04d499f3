#include "gnc/nodes/trajectory_update_node.hpp"

#include "gnc/nodes/predictor_config_factory.hpp"
#include "gnc/nodes/shared_catalog.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::nodes {

TrajectoryUpdateNode::TrajectoryUpdateNode(const scenario::Scenario& s, bus::Bus& bus)
    : scenario_(s),
      bus_(bus),
      period_ticks_(scenario::update_period_ticks(s)),
      latency_ticks_(scenario::update_latency_ticks(s)),
      trigger_(update_thresholds(s)),
      next_update_tick_(period_ticks_) {
  bus_.subscribe(msg::Topic::NavEstimate, [this](const msg::Message& m) { on_nav(std::get<msg::NavEstimate>(m)); });
  bus_.subscribe(msg::Topic::RunResult, [this](const msg::Message&) { finished_ = true; });
}

TrajectoryUpdateNode::~TrajectoryUpdateNode() = default;

void TrajectoryUpdateNode::publish(msg::ReferenceTrajectory ref, uint32_t computed_tick, uint32_t valid_from_tick) {
  ref.seq = ++refs_published_;
  ref.computed_tick = computed_tick;
  ref.valid_from_tick = valid_from_tick;
  if (ref.valid) trigger_.track(ref);
  bus_.publish(ref);
}

void TrajectoryUpdateNode::start() {
  const scenario::TrajectoryUpdate& u = scenario_.guidance.trajectory_update;
  if (scenario::uses_catalog(u)) {
    generator_ = std::make_unique<SensitivityReference>(scenario_, load_catalog(scenario_));
    publish(generator_->nominal(), 0, 0);
    if (u.mode == scenario::UpdateMode::Sensitivity && u.sensitivity.predictor_corrector_fallback) {
      fallback_ = std::make_unique<trajectory_update::PredictorCorrector>(predictor_config(scenario_),
                                                                       predictor_corrector_options(scenario_));
      fallback_->initial();  // the warm start of the first re-plan; the catalog nominal is flown
    }
  } else if (u.mode == scenario::UpdateMode::Fixed) {
    design_ = design_fixed_reference(scenario_, make_tracker_config(scenario_));
    publish(design_.reference, 0, 0);
  } else if (u.mode == scenario::UpdateMode::PredictorCorrector) {
    planner_ = std::make_unique<trajectory_update::PredictorCorrector>(predictor_config(scenario_),
                                                                      predictor_corrector_options(scenario_));
    publish(planner_->initial().reference, 0, 0);
  }
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, refs_published_, ""});
}

void TrajectoryUpdateNode::on_nav(const msg::NavEstimate& n) {
  const scenario::TrajectoryUpdate& u = scenario_.guidance.trajectory_update;
  const bool updating = u.mode == scenario::UpdateMode::Sensitivity;
  if (updating && u.asynchronous.enabled) trigger_.observe(n);
  if (n.tick != next_update_tick_) return;
  next_update_tick_ += period_ticks_;
  if (updating && (!u.asynchronous.enabled || trigger_.needs_update())) {
    msg::ReferenceTrajectory theta = sensitivity_update(n);
    const bool accepted = theta.valid;
    publish(std::move(theta), n.tick, n.tick + latency_ticks_);
    if (fallback_) {  // re-planned on every update, flown when Theta rejects
      trajectory_update::PredictorPlan plan = fallback_->update(n);
      if (!accepted) publish(std::move(plan.reference), n.tick, n.tick + latency_ticks_);
    }
  }
  if (planner_) publish(planner_->update(n).reference, n.tick, n.tick + latency_ticks_);
  // Acknowledge the update slot (with the count including a reference just published).
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Running, n.tick, refs_published_, ""});
}

msg::ReferenceTrajectory TrajectoryUpdateNode::sensitivity_update(const msg::NavEstimate& n) {
  return generator_->update(n);  // reason: the verdict text (trajectory_update/update_verdict.hpp)
}

std::string TrajectoryUpdateNode::waiting_for() const {
  return "NavEstimate from navigation for tick " + std::to_string(next_update_tick_);
}

}  // namespace gnc::nodes
