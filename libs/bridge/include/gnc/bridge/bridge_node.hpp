// The bridge node: takes the drag-tracking node's place in the lockstep protocol
// (docs/architecture.md) and lets the LEON2 guest compute the command. It subscribes to what
// the drag-tracking node subscribes to (Tick, NavEstimate, ReferenceTrajectory, RunResult),
// relays every reference to the guest as it arrives, and once the inputs of tick k are complete
// (Tick(k), NavEstimate(k), every reference up to Tick(k).refs_published) sends a StepRequest
// and blocks until the guest's StepReply, which it publishes as BankCommand(k). Its statuses
// carry NodeId::DragTracking (the role it plays). Because the guest answers exactly one request
// per tick from the same inputs, the result does not depend on timing.
//
// Real-time mode: a StepReply that arrives later than slot_s after its request has missed its
// slot, as an overrun task on the bench: it is counted (LinkStats::slot_misses) and not used;
// the previous command is published again for tick k (the guest's tracker has still advanced its
// own state with the late step). The run is then timing dependent, as on the bench.
//
// Faults: a guest that does not answer within reply_timeout_s, closes the link, or sends a
// Fault ends the run (std::runtime_error naming the tick, the link and the guest process state).
// Frames from the guest with a bad CRC or length are dropped and counted (LinkStats).
// Fault injection for tests (bridge_options_from_env): GNC_LEON2_CORRUPT=N precedes every Nth
// frame to the guest by a damaged copy (alternately bad CRC and bad length);
// GNC_LEON2_STOP_AT=K stops (SIGSTOP) the guest process before the request of tick K.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "gnc/bridge/guest_session.hpp"
#include "gnc/bus/bus.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::bridge {

struct BridgeOptions {
  double reply_timeout_s = 15.0;
  std::uint32_t corrupt_every = 0;  // 0: no injection
  std::uint32_t stop_guest_at_tick = 0;  // 0: never
  std::string stats_path;  // written when the node is destroyed (JSON, LinkStats); empty: not written
  double slot_s = 0.0;     // real-time mode: a reply later than this after its request misses its slot
};

// reply_timeout_s = half the scenario's transport.timeout_s (so the bridge, not the environment
// waiting for its command, reports a silent guest), the injections from the environment, and in
// real-time mode (simulation.realtime_factor > 0) slot_s = one tick of wall clock,
// 1 / (simulation.rate_hz * realtime_factor).
BridgeOptions bridge_options_from_env(const scenario::Scenario& s);

class BridgeNode final : public nodes::Node {
 public:
  // Performs the handshake (guest Ready, TrackerSetup, SetupAck) before returning; throws
  // std::runtime_error if it fails. The scenario must not be in open-loop mode.
  BridgeNode(const scenario::Scenario& s, bus::Bus& bus, std::unique_ptr<GuestLink> link, BridgeOptions o);
  ~BridgeNode() override;
  msg::NodeId id() const override { return msg::NodeId::DragTracking; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;
  const LinkStats& stats() const { return session_.stats(); }

 private:
  void try_step();

  bus::Bus& bus_;
  BridgeOptions options_;
  GuestSession session_;
  std::uint32_t references_ = 0;       // relayed so far
  std::uint32_t max_ref_seq_ = 0;
  std::optional<msg::Tick> tick_;
  std::optional<msg::NavEstimate> nav_;
  std::uint32_t next_tick_ = 0;
  msg::BankCommand held_;  // last command published
  bool finished_ = false;
};

}  // namespace gnc::bridge
