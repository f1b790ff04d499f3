#include "gnc/bridge/bridge_node.hpp"

#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "gnc/bridge/tracker_setup.hpp"
#include "gnc/bridge/update_setup.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bridge {

using wire::MsgType;

namespace {
std::uint32_t env_u32(const char* name) {
  const char* v = std::getenv(name);
  return v ? static_cast<std::uint32_t>(std::strtoul(v, nullptr, 10)) : 0u;
}

// The frames of a guest tracker fed locally (the fallback after a guest loss).
void feed(guest::GuestTracker& g, const std::vector<std::uint8_t>& frame, std::vector<std::uint8_t>& out) {
  g.receive(frame.data(), frame.size(), out);
}
}  // namespace

bool guest_runs_update(const scenario::Scenario& s) {
  const scenario::UpdateMode m = s.guidance.trajectory_update.mode;
  return s.guidance.target == scenario::GuidanceTarget::Leon2Qemu &&
         (m == scenario::UpdateMode::Sensitivity || m == scenario::UpdateMode::PredictorCorrector);
}

BridgeOptions bridge_options_from_env(const scenario::Scenario& s) {
  BridgeOptions o;
  o.reply_timeout_s = 0.5 * s.transport.timeout_s;
  o.corrupt_every = env_u32("GNC_LEON2_CORRUPT");
  o.stop_guest_at_tick = env_u32("GNC_LEON2_STOP_AT");
  if (s.simulation.realtime_factor > 0.0) {
    o.slot_s = 1.0 / (s.simulation.rate_hz * s.simulation.realtime_factor);
    o.update_slot_s = std::max<std::uint32_t>(1, scenario::update_latency_ticks(s)) * o.slot_s;
  }
  o.keep_last_on_loss = s.guidance.leon2.on_guest_loss == scenario::GuestLoss::KeepLastTrajectory;
  return o;
}

BridgeNode::BridgeNode(const scenario::Scenario& s, bus::Bus& bus, std::unique_ptr<GuestLink> link, BridgeOptions o)
    : bus_(bus),
      options_(std::move(o)),
      session_(std::move(link), options_.reply_timeout_s, options_.corrupt_every),
      setup_(make_tracker_setup(s)),
      update_role_(guest_runs_update(s)) {
  session_.set_slot(options_.slot_s);
  session_.set_update_slot(options_.update_slot_s);
  if (s.guidance.trajectory_update.mode == scenario::UpdateMode::OpenLoop)
    throw std::runtime_error("guidance.target leon2-qemu runs the drag tracker on the guest: "
                             "guidance.trajectory_update.mode open_loop has no tracker to run");
  const bool sensitivity = s.guidance.trajectory_update.mode == scenario::UpdateMode::Sensitivity;
  if (update_role_ && sensitivity && s.guidance.trajectory_update.asynchronous.enabled)
    throw std::runtime_error("guidance.target leon2-qemu: the asynchronous trajectory update "
                             "(guidance.trajectory_update.asynchronous.enabled) does not run on the guest");
  session_.handshake(setup_);
  if (update_role_ && sensitivity) {
    if (options_.catalog_file.empty()) throw std::runtime_error("leon2 bridge: no catalog file for the online update");
    const wire::UpdateSetup u =
        make_update_setup(s, options_.catalog_file, options_.catalog_source, options_.catalog_address);
    nominal_ = session_.setup_update(u, options_.catalog_file, options_.catalog_load_timeout_s);
    guest_fallback_ = s.guidance.trajectory_update.sensitivity.predictor_corrector_fallback;
    if (guest_fallback_) session_.setup_predictor(make_predictor_setup(s, wire::PredictorRole::Fallback));
  } else if (update_role_) {  // mode predictor_corrector
    nominal_ = *session_.setup_predictor(make_predictor_setup(s, wire::PredictorRole::Planner));
  }
  if (update_role_) {
    update_period_ = scenario::update_period_ticks(s);
    next_update_tick_ = update_period_;
  }
  bus_.subscribe(msg::Topic::Tick, [this](const msg::Message& m) {
    const auto& t = std::get<msg::Tick>(m);
    if (t.final) finished_ = true;
    if (t.tick_number == next_tick_ && !t.final) tick_ = t;
    try_step();
  });
  bus_.subscribe(msg::Topic::NavEstimate, [this](const msg::Message& m) {
    const auto& n = std::get<msg::NavEstimate>(m);
    if (n.tick == next_tick_) nav_ = n;
    try_step();
  });
  if (!update_role_) {
    bus_.subscribe(msg::Topic::ReferenceTrajectory, [this](const msg::Message& m) {
      const auto& r = std::get<msg::ReferenceTrajectory>(m);
      keep(r);
      if (fallback_) {
        std::vector<std::uint8_t> out;
        feed(*fallback_, wire::frame_of(MsgType::Reference, r), out);
      } else {
        session_.send(MsgType::Reference, wire::encode(r));
      }
      ++references_;
      max_ref_seq_ = std::max(max_ref_seq_, r.seq);
      try_step();
    });
  }
  bus_.subscribe(msg::Topic::RunResult, [this](const msg::Message&) { finished_ = true; });
}

BridgeNode::~BridgeNode() {
  if (options_.stats_path.empty()) return;
  std::ofstream out(options_.stats_path);
  out << to_json(session_.stats()) << "\n";
}

void BridgeNode::keep(const msg::ReferenceTrajectory& r) {
  auto it = std::lower_bound(known_.begin(), known_.end(), r.seq,
                             [](const msg::ReferenceTrajectory& a, std::uint32_t seq) { return a.seq < seq; });
  if (it != known_.end() && it->seq == r.seq)
    *it = r;
  else
    known_.insert(it, r);
}

void BridgeNode::start() {
  if (update_role_) {  // as the trajectory-update node's start: the nominal, then Ready
    nominal_.seq = refs_published_ = 1;
    keep(nominal_);
    bus_.publish(nominal_);
    bus_.publish(msg::NodeStatus{msg::NodeId::TrajectoryUpdate, msg::NodeState::Ready, 0, refs_published_,
                                 "leon2 guest: online update"});
  }
  bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, 0, "leon2 bridge: " + session_.link().description()});
}

void BridgeNode::lose_guest(std::uint32_t k, const std::string& why) {
  LinkStats& st = session_.mutable_stats();
  st.guest_lost_at_tick = k;
  st.guest_lost_reason = why;
  session_.link().signal(SIGKILL);
  fallback_ = std::make_unique<guest::GuestTracker>();
  std::vector<std::uint8_t> out;
  feed(*fallback_, wire::frame_of(MsgType::Setup, setup_), out);
  for (const msg::ReferenceTrajectory& r : known_) feed(*fallback_, wire::frame_of(MsgType::Reference, r), out);
}

void BridgeNode::run_update(std::uint32_t k, const msg::NavEstimate& nav) {
  if (fallback_) return;  // the guest is lost: no new trajectory, the status still acknowledges the slot
  wire::UpdateReply reply = session_.update(wire::UpdateRequest{k, nav});
  const bool rejected_on_guest = !reply.reference.valid;
  publish_update(std::move(reply));
  if (guest_fallback_ && rejected_on_guest) publish_update(session_.next_update_reply(k));
}

void BridgeNode::publish_update(wire::UpdateReply reply) {
  msg::ReferenceTrajectory& r = reply.reference;
  if (session_.last_update_missed_slot()) {
    session_.drop_reference(r.seq);  // the guest's tracker never flies it
    r.valid = false;
    r.reason = "missed its slot: reply after " + std::to_string(1e3 * session_.last_update_s()) + " ms, slot " +
               std::to_string(1e3 * options_.update_slot_s) + " ms (" + r.reason + ")";
  }
  refs_published_ = r.seq;
  keep(r);
  bus_.publish(r);
}

msg::BankCommand BridgeNode::step(std::uint32_t k, double time_s, std::uint32_t announced, const msg::NavEstimate& nav) {
  const wire::StepRequest q{k, time_s, announced, nav};
  if (fallback_) {
    std::vector<std::uint8_t> out;
    feed(*fallback_, wire::frame_of(MsgType::StepRequest, q), out);
    wire::FrameDecoder d;
    d.push(out.data(), out.size());
    wire::Frame f;
    wire::StepReply reply;
    if (!d.next(f) || !wire::decode(f.payload, reply)) throw std::runtime_error("leon2 bridge: host fallback tracker failed");
    return reply.command;
  }
  const wire::StepReply reply = session_.step(q);
  if (!session_.last_step_missed_slot()) return reply.command;
  msg::BankCommand c = held_;  // the late result is not used: the previous command again
  c.tick = k;
  c.time_s = time_s;
  return c;
}

void BridgeNode::try_step() {
  if (!tick_ || !nav_) return;
  const std::uint32_t announced = tick_->refs_published;
  if (!update_role_ && announced > 0 && (max_ref_seq_ < announced || references_ < announced)) return;
  const std::uint32_t k = tick_->tick_number;
  if (options_.stop_guest_at_tick && k == options_.stop_guest_at_tick && !fallback_) session_.link().signal(SIGSTOP);
  const double time_s = tick_->time_s;
  const msg::NavEstimate nav = *nav_;
  tick_.reset();
  nav_.reset();
  ++next_tick_;
  const bool update_tick = update_role_ && k == next_update_tick_;
  if (update_tick) next_update_tick_ += update_period_;
  msg::BankCommand c;
  try {
    if (update_tick) run_update(k, nav);
    c = step(k, time_s, announced, nav);
  } catch (const std::runtime_error& e) {
    if (!options_.keep_last_on_loss || fallback_) throw;
    lose_guest(k, e.what());
    c = step(k, time_s, announced, nav);
  }
  if (update_tick)  // acknowledges the update slot (with the count including a reference just published)
    bus_.publish(msg::NodeStatus{msg::NodeId::TrajectoryUpdate, msg::NodeState::Running, k, refs_published_, ""});
  held_ = c;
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
