#include "gnc/nodes/environment_node.hpp"

#include <fstream>
#include <stdexcept>
#include <thread>

#include "gnc/models/constants.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::nodes {

EnvironmentNode::EnvironmentNode(const scenario::Scenario& s, bus::Bus& bus, std::set<msg::NodeId> peers)
    : scenario_(s),
      bus_(bus),
      sim_(s),
      peers_(std::move(peers)),
      trajectory_period_ticks_(scenario::update_period_ticks(s)),
      stop_energy_jkg_(scenario::stop_energy_jkg(s)) {
  bus_.subscribe(msg::Topic::NodeStatus, [this](const msg::Message& m) { on_status(std::get<msg::NodeStatus>(m)); });
  bus_.subscribe(msg::Topic::NavEstimate, [this](const msg::Message& m) { on_nav(std::get<msg::NavEstimate>(m)); });
  bus_.subscribe(msg::Topic::BankCommand, [this](const msg::Message& m) { on_command(std::get<msg::BankCommand>(m)); });
  bus_.subscribe(msg::Topic::ReferenceTrajectory,
                 [this](const msg::Message& m) { on_reference(std::get<msg::ReferenceTrajectory>(m)); });
}

void EnvironmentNode::start() {
  wall_start_ = std::chrono::steady_clock::now();
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, 0, ""});
  if (peers_.empty()) publish_tick();
}

bool EnvironmentNode::is_trajectory_tick(uint32_t k) const {
  return peers_.count(msg::NodeId::TrajectoryUpdate) && k > 0 && k % trajectory_period_ticks_ == 0;
}

void EnvironmentNode::on_status(const msg::NodeStatus& s) {
  if (finished_ || s.node == id()) return;
  if (s.state == msg::NodeState::Failed) {
    finish(msg::RunStatus::Failed, std::string(msg::node_name(s.node)) + " failed: " + s.message);
    return;
  }
  if (s.node == msg::NodeId::TrajectoryUpdate) refs_published_ = std::max(refs_published_, s.refs_published);
  if (!started_) {
    if (s.state == msg::NodeState::Ready && peers_.count(s.node)) ready_.insert(s.node);
    if (ready_.size() == peers_.size()) publish_tick();
    return;
  }
  if (s.node == msg::NodeId::TrajectoryUpdate && s.state == msg::NodeState::Running) {
    trajectory_status_[s.tick] = s;
    try_advance();
  }
}

void EnvironmentNode::on_nav(const msg::NavEstimate& n) {
  if (finished_ || !started_ || n.tick != sim_.tick()) return;
  nav_ = n;
  try_advance();
}

void EnvironmentNode::on_command(const msg::BankCommand& c) {
  if (finished_ || !started_ || c.tick != sim_.tick()) return;
  command_ = c;
  try_advance();
}

void EnvironmentNode::on_reference(const msg::ReferenceTrajectory& r) {
  // The references published at start (computed_tick 0) are not updates.
  if (finished_ || r.source != msg::ReferenceSource::Sensitivity || r.computed_tick == 0) return;
  updates_.add(trajectory_update::parse_verdict(r.reason), r.valid, r.computed_tick);
}

void EnvironmentNode::publish_tick() {
  started_ = true;
  const uint32_t k = sim_.tick();
  if (scenario_.simulation.realtime_factor > 0.0) {
    const auto due = wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double>(sim_.time_s() / scenario_.simulation.realtime_factor));
    std::this_thread::sleep_until(due);
  }
  truth_ = sim_.truth();
  nav_.reset();
  command_.reset();
  bus_.publish(*truth_);
  bus_.publish(sim_.imu());
  bus_.publish(msg::Tick{k, sim_.time_s(), refs_published_, false});
}

void EnvironmentNode::try_advance() {
  const uint32_t k = sim_.tick();
  const bool need_traj = is_trajectory_tick(k);
  if (!nav_ || (!command_ && peers_.count(msg::NodeId::DragTracking))) return;
  if (need_traj && !trajectory_status_.count(k)) return;
  if (need_traj) {
    refs_published_ = std::max(refs_published_, trajectory_status_[k].refs_published);
    trajectory_status_.erase(trajectory_status_.begin(), trajectory_status_.upper_bound(k));
  }
  const msg::BankCommand cmd = command_ ? *command_ : msg::BankCommand{};
  log_.add(LogRow{*truth_, *nav_, cmd});
  if (nav_->energy_jkg <= stop_energy_jkg_) return finish(msg::RunStatus::Completed, "target energy reached");
  if (truth_->altitude_m < scenario_.stop.altitude_floor_m)
    return finish(msg::RunStatus::Completed, "altitude floor reached before the target energy");
  if (sim_.time_s() >= scenario_.stop.max_time_s)
    return finish(msg::RunStatus::Completed, "maximum time reached before the target energy");
  try {
    sim_.step(cmd.bank_cmd_rad);
  } catch (const std::exception& e) {
    return finish(msg::RunStatus::Failed, std::string("integration failed: ") + e.what());
  }
  publish_tick();
}

void EnvironmentNode::finish(msg::RunStatus status, const std::string& message) {
  finished_ = true;
  msg::RunResult r;
  r.status = status;
  r.message = message;
  r.ticks = sim_.tick();
  if (truth_) {
    r.time_s = truth_->time_s;
    r.altitude_m = truth_->altitude_m;
    r.longitude_rad = truth_->longitude_rad;
    r.latitude_rad = truth_->latitude_rad;
    r.velocity_mps = truth_->velocity_mps;
    r.dynamic_pressure_pa = truth_->dynamic_pressure_pa;
  }
  if (status == msg::RunStatus::Failed) failure_ = message;
  bus_.publish(msg::Tick{sim_.tick(), sim_.time_s(), refs_published_, true});
  bus_.publish(r);
  result_ = r;
}

std::string EnvironmentNode::waiting_for() const {
  if (!started_) {
    std::string missing;
    for (msg::NodeId n : peers_)
      if (!ready_.count(n)) missing += std::string(missing.empty() ? "" : ", ") + msg::node_name(n);
    return "Ready from " + missing;
  }
  const uint32_t k = sim_.tick();
  std::string what;
  if (!nav_) what += "NavEstimate from navigation";
  if (!command_ && peers_.count(msg::NodeId::DragTracking))
    what += std::string(what.empty() ? "" : ", ") + "BankCommand from drag_tracking";
  if (is_trajectory_tick(k) && !trajectory_status_.count(k))
    what += std::string(what.empty() ? "" : ", ") + "NodeStatus from trajectory_update";
  return what + " for tick " + std::to_string(k);
}

RunSummary EnvironmentNode::summary() const {
  RunSummary s;
  s.scenario = scenario_.name;
  s.result = result_;
  constexpr double d = models::kDegToRad;
  s.miss = guidance::miss_distance({scenario_.entry.longitude_deg * d, scenario_.entry.latitude_deg * d},
                         {scenario_.target.longitude_deg * d, scenario_.target.latitude_deg * d},
                         scenario_.target.altitude_m, {result_.longitude_rad, result_.latitude_rad},
                         result_.altitude_m);
  s.peaks = log_.peaks();
  s.ticks = result_.ticks;
  if (!log_.rows().empty()) s.reversals = log_.rows().back().command.reversals;
  s.references = refs_published_;
  std::set<uint32_t> flown;
  for (const LogRow& r : log_.rows())
    if (r.command.ref_seq != 0) flown.insert(r.command.ref_seq);
  s.references_flown = static_cast<uint32_t>(flown.size());
  s.updates = updates_;
  return s;
}

void EnvironmentNode::write_outputs(const std::string& dir) const {
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
  };
  write("trajectory.csv", log_.csv());
  write("summary.json", summary_json(summary()));
}

}  // namespace gnc::nodes
