// The drag-tracking node (10 Hz): Tick(k) + NavEstimate(k) + every reference up to seq
// Tick(k).refs_published -> BankCommand(k). Uses the newest valid reference with
// valid_from_tick <= k (a new one resets the integral: synchronous mode). Mode open_loop
// (guidance.trajectory_update.mode) flies the scenario's bank schedule instead.
// When tracking runs slower than the lockstep (guidance.tracking.rate_hz), the command is
// recomputed every tracking_every_ticks and held in between.
#pragma once

#include <map>
#include <optional>

#include "gnc/bus/bus.hpp"
#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

class DragTrackingNode final : public Node {
 public:
  DragTrackingNode(const scenario::Scenario& s, bus::Bus& bus);
  msg::NodeId id() const override { return msg::NodeId::DragTracking; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;

 private:
  void try_command();
  const msg::ReferenceTrajectory* reference_for(uint32_t tick, uint32_t refs_published) const;

  scenario::Scenario scenario_;
  bus::Bus& bus_;
  guidance::DragTracker tracker_;
  uint32_t every_ticks_;
  bool open_loop_;
  std::map<uint32_t, msg::ReferenceTrajectory> references_;  // by seq
  uint32_t active_seq_ = 0;
  std::optional<msg::Tick> tick_;
  std::optional<msg::NavEstimate> nav_;
  uint32_t next_tick_ = 0;
  msg::BankCommand held_;
  bool finished_ = false;
};

}  // namespace gnc::nodes
