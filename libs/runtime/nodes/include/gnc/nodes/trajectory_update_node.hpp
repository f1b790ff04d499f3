// The trajectory-update node (0.1 Hz). NavEstimate(k) on update ticks -> [ReferenceTrajectory]
// + NodeStatus{tick k, refs_published}. Modes (guidance.trajectory_update):
//  - fixed: publishes one reference at start (seq 1, valid from tick 0) and only acknowledges
//    afterwards; the reference is the offline design (reference_design.hpp) or, with
//    fixed_reference: catalog, the catalog's nominal optimal trajectory;
//  - open_loop: publishes no reference, acknowledges only;
//  - sensitivity (two-degree-of-freedom guidance, Section 6.4, docs/two_dof.md): publishes the
//    catalog's nominal at start, then on every update tick k runs Theta on NavEstimate(k)
//    (sensitivity_reference.hpp) and publishes the result with valid_from_tick = k + latency,
//    valid or rejected, its reason Theta's outcome and the tau of the nearest reference
//    (trajectory_update/update_verdict.hpp). Asynchronous (asynchronous.enabled): on an update tick
//    it recomputes only when the tracked trajectory's errors cross a threshold
//    (trajectory_update/update_trigger.hpp), else it only acknowledges;
//    With sensitivity.predictor_corrector_fallback the node also re-plans by the
//    predictor-corrector below on every update and publishes that plan right after a rejected
//    Theta result (same ticks), so the tracker flies it (docs/two_dof.md);
//  - predictor_corrector (Section 3.2.2, docs/predictor_corrector.md): publishes a plan from the
//    unperturbed entry at start, then on every update tick k re-plans from NavEstimate(k)
//    (trajectory_update/predictor_corrector.hpp) and publishes it with valid_from_tick = k + latency.
#pragma once

#include <memory>

#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/nodes/reference_design.hpp"
#include "gnc/nodes/sensitivity_reference.hpp"
#include "gnc/scenario/scenario.hpp"
#include "gnc/trajectory_update/predictor_corrector.hpp"
#include "gnc/trajectory_update/update_trigger.hpp"

namespace gnc::nodes {

class TrajectoryUpdateNode final : public Node {
 public:
  TrajectoryUpdateNode(const scenario::Scenario& s, bus::Bus& bus);
  ~TrajectoryUpdateNode() override;
  msg::NodeId id() const override { return msg::NodeId::TrajectoryUpdate; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;
  const ReferenceDesign& design() const { return design_; }

 private:
  void on_nav(const msg::NavEstimate& n);
  void publish(msg::ReferenceTrajectory ref, uint32_t computed_tick, uint32_t valid_from_tick);
  msg::ReferenceTrajectory sensitivity_update(const msg::NavEstimate& n);

  scenario::Scenario scenario_;
  bus::Bus& bus_;
  uint32_t period_ticks_;
  uint32_t latency_ticks_;
  ReferenceDesign design_;
  std::unique_ptr<SensitivityReference> generator_;  // modes using the catalog
  std::unique_ptr<trajectory_update::PredictorCorrector> planner_;   // mode predictor_corrector
  std::unique_ptr<trajectory_update::PredictorCorrector> fallback_;  // mode sensitivity, predictor_corrector_fallback
  trajectory_update::UpdateTrigger trigger_;
  uint32_t refs_published_ = 0;
  uint32_t next_update_tick_;
  bool finished_ = false;
};

}  // namespace gnc::nodes
