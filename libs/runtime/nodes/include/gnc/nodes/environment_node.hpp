// The environment simulation node: owns the lockstep clock and the truth (docs/architecture.md).
// Waits for every other node's Ready, then per tick k publishes TruthState(k), ImuSample(k),
// Tick(k); once NavEstimate(k), BankCommand(k) and, on trajectory-update ticks, the
// trajectory-update status for k are in, it checks the stop condition and integrates to k+1.
// It counts the outcomes of the sensitivity updates (ReferenceTrajectory.reason, update_stats.hpp).
// It keeps the run log and writes DIR/trajectory.csv and DIR/summary.json at the end.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/nodes/run_log.hpp"
#include "gnc/nodes/update_stats.hpp"
#include "gnc/scenario/scenario.hpp"
#include "gnc/sim/environment_simulation.hpp"

namespace gnc::nodes {

class EnvironmentNode final : public Node {
 public:
  // peers: the nodes that must report Ready before tick 0 (and answer every tick).
  EnvironmentNode(const scenario::Scenario& s, bus::Bus& bus, std::set<msg::NodeId> peers);
  msg::NodeId id() const override { return msg::NodeId::Environment; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;

  const RunLog& log() const { return log_; }
  const msg::RunResult& result() const { return result_; }
  RunSummary summary() const;
  // Writes trajectory.csv and summary.json (without transport and node pids) into dir.
  void write_outputs(const std::string& dir) const;

 private:
  void on_status(const msg::NodeStatus& s);
  void on_nav(const msg::NavEstimate& n);
  void on_command(const msg::BankCommand& c);
  void on_reference(const msg::ReferenceTrajectory& r);
  void try_advance();
  void publish_tick();
  void finish(msg::RunStatus status, const std::string& message);
  bool is_trajectory_tick(uint32_t k) const;

  scenario::Scenario scenario_;
  bus::Bus& bus_;
  sim::EnvironmentSimulation sim_;
  std::set<msg::NodeId> peers_;
  std::set<msg::NodeId> ready_;
  bool started_ = false;
  bool finished_ = false;
  uint32_t refs_published_ = 0;
  uint32_t trajectory_period_ticks_;
  double stop_energy_jkg_;
  std::optional<msg::TruthState> truth_;  // current tick's
  std::optional<msg::NavEstimate> nav_;
  std::optional<msg::BankCommand> command_;
  std::map<uint32_t, msg::NodeStatus> trajectory_status_;
  RunLog log_;
  UpdateStats updates_;  // sensitivity updates (computed_tick > 0) by Theta outcome
  msg::RunResult result_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace gnc::nodes
