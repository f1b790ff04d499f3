#include "gnc/bridge/bridge_node.hpp"

#include <signal.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "gnc/bridge/tracker_setup.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bridge {

using wire::MsgType;

namespace {
std::uint32_t env_u32(const char* name) {
  const char* v = std::getenv(name);
  return v ? static_cast<std::uint32_t>(std::strtoul(v, nullptr, 10)) : 0u;
}
}  // namespace

BridgeOptions bridge_options_from_env(const scenario::Scenario& s) {
  BridgeOptions o;
  o.reply_timeout_s = 0.5 * s.transport.timeout_s;
  o.corrupt_every = env_u32("GNC_LEON2_CORRUPT");
  o.stop_guest_at_tick = env_u32("GNC_LEON2_STOP_AT");
  if (s.simulation.realtime_factor > 0.0) o.slot_s = 1.0 / (s.simulation.rate_hz * s.simulation.realtime_factor);
  return o;
}

BridgeNode::BridgeNode(const scenario::Scenario& s, bus::Bus& bus, std::unique_ptr<GuestLink> link, BridgeOptions o)
    : bus_(bus), options_(std::move(o)), session_(std::move(link), options_.reply_timeout_s, options_.corrupt_every) {
  session_.set_slot(options_.slot_s);
  if (s.guidance.trajectory_update.mode == scenario::UpdateMode::OpenLoop)
    throw std::runtime_error("guidance.target leon2-qemu runs the drag tracker on the guest: "
                             "guidance.trajectory_update.mode open_loop has no tracker to run");
  session_.handshake(make_tracker_setup(s));
  bus_.subscribe(msg::Topic::Tick, [this](const msg::Message& m) {
    const auto& t = std::get<msg::Tick>(m);
    if (t.final) finished_ = true;
    if (t.tick == next_tick_ && !t.final) tick_ = t;
    try_step();
  });
  bus_.subscribe(msg::Topic::NavEstimate, [this](const msg::Message& m) {
    const auto& n = std::get<msg::NavEstimate>(m);
    if (n.tick == next_tick_) nav_ = n;
    try_step();
  });
  bus_.subscribe(msg::Topic::ReferenceTrajectory, [this](const msg::Message& m) {
    const auto& r = std::get<msg::ReferenceTrajectory>(m);
    session_.send(MsgType::Reference, wire::encode(r));
    ++references_;
    max_ref_seq_ = std::max(max_ref_seq_, r.seq);
    try_step();
  });
  bus_.subscribe(msg::Topic::RunResult, [this](const msg::Message&) { finished_ = true; });
}

BridgeNode::~BridgeNode() {
  if (options_.stats_path.empty()) return;
  std::ofstream out(options_.stats_path);
  out << to_json(session_.stats()) << "\n";
}

void BridgeNode::start() {
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, 0, "leon2 bridge: " + session_.link().description()});
}

void BridgeNode::try_step() {
  if (!tick_ || !nav_) return;
  const std::uint32_t announced = tick_->refs_published;
  if (announced > 0 && (max_ref_seq_ < announced || references_ < announced)) return;
  const std::uint32_t k = tick_->tick;
  if (options_.stop_guest_at_tick && k == options_.stop_guest_at_tick) session_.link().signal(SIGSTOP);
  const double time_s = tick_->time_s;
  const wire::StepReply reply = session_.step(wire::StepRequest{k, time_s, announced, *nav_});
  tick_.reset();
  nav_.reset();
  ++next_tick_;
  if (!session_.last_step_missed_slot()) {
    held_ = reply.command;
  } else {
    held_.tick = k;  // the late result is not used: the previous command again
    held_.time_s = time_s;
  }
  bus_.publish(held_);
}

std::string BridgeNode::waiting_for() const {
  std::string what;
  if (!tick_) what = "Tick from environment";
  if (!nav_) what += std::string(what.empty() ? "" : ", ") + "NavEstimate from navigation";
  if (tick_ && nav_) what = "ReferenceTrajectory up to seq " + std::to_string(tick_->refs_published) + " from trajectory_update";
  return what + " for tick " + std::to_string(next_tick_);
}

}  // namespace gnc::bridge
