// The trajectory-update node (0.1 Hz). Mode `fixed`: publishes the offline-designed reference
// (reference_design.hpp) once at start (seq 1, valid from tick 0) and, on every update tick,
// acknowledges with its status. Mode `open_loop`: publishes no reference, acknowledges only.
// NavEstimate(k) on update ticks -> [ReferenceTrajectory] + NodeStatus{tick k, refs_published}.
#pragma once

#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/nodes/reference_design.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

class TrajectoryUpdateNode final : public Node {
 public:
  TrajectoryUpdateNode(const scenario::Scenario& s, bus::Bus& bus);
  msg::NodeId id() const override { return msg::NodeId::TrajectoryUpdate; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;
  const ReferenceDesign& design() const { return design_; }

 private:
  void on_nav(const msg::NavEstimate& n);

  scenario::Scenario scenario_;
  bus::Bus& bus_;
  uint32_t period_ticks_;
  ReferenceDesign design_;
  uint32_t refs_published_ = 0;
  uint32_t next_update_tick_;
  bool finished_ = false;
};

}  // namespace gnc::nodes
