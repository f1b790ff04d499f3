// The bridge node: takes the drag-tracking node's place in the lockstep protocol
// (docs/architecture.md) and lets the LEON2 guest compute the command. It subscribes to what
// the drag-tracking node subscribes to (Tick, NavEstimate, ReferenceTrajectory, RunResult),
// relays every reference to the guest as it arrives, and once the inputs of tick k are complete
// (Tick(k), NavEstimate(k), every reference up to Tick(k).refs_published) sends a StepRequest
// and blocks until the guest's StepReply, which it publishes as BankCommand(k). Its statuses
// carry NodeId::DragTracking (the role it plays). Because the guest answers exactly one request
// per tick from the same inputs, the result does not depend on timing.
//
// With trajectory-update mode sensitivity or predictor_corrector (guest_runs_update) the guest
// also does the trajectory-update node's job and the bridge takes that role too (the native node
// is not started): at start it publishes the guest's first reference (seq 1: the catalog
// nominal, or the predictor-corrector's plan from the nominal entry) and a Ready status of
// NodeId::TrajectoryUpdate; on every update tick k (k = n period) it sends UpdateRequest(k)
// with NavEstimate(k) before the step of tick k and publishes the guest's reference (valid or
// rejected, seq / computed_tick / valid_from_tick as the node sets them) and the
// TrajectoryUpdate status {Running, k, refs_published}. With the predictor-corrector fallback
// (the hybrid) a rejected Theta reference is followed by the guest's plan, published the same way.
// It does not subscribe to ReferenceTrajectory then (it publishes them; the guest's tracker
// already has them).
//
// Real-time mode: a StepReply that arrives later than slot_s after its request has missed its
// slot, as an overrun task on the bench: it is counted (LinkStats::slot_misses) and not used;
// the previous command is published again for tick k (the guest's tracker has still advanced its
// own state with the late step). An UpdateReply later than update_slot_s (the reference must be
// there before its valid_from_tick: latency ticks of wall clock, at least one) has missed its
// slot: counted (update_slot_misses), published as rejected ("missed its slot ..."), and
// dropped on the guest (DropReference), so the tracker keeps the last valid trajectory. The
// run is then timing dependent, as on the bench.
//
// Faults: a guest that does not answer within reply_timeout_s, closes the link, or sends a
// Fault ends the run (std::runtime_error naming the tick, the link and the guest process state)
// unless keep_last_on_loss (guidance.leon2.on_guest_loss: keep_last_trajectory): then the
// bridge records the loss (LinkStats::guest_lost_at_tick, guest_lost_reason), stops the guest,
// and goes on tracking on the host with the same portable tracker code
// (guest::GuestTracker, host build) given the set-up and every reference known so far:
// it flies the last valid trajectory (the tracker's integral state starts anew at the loss);
// update ticks are acknowledged without a new reference.
// Frames from the guest with a bad CRC or length are dropped and counted (LinkStats).
// Fault injection for tests (bridge_options_from_env): GNC_LEON2_CORRUPT=N precedes every Nth
// frame to the guest by a damaged copy (alternately bad CRC and bad length);
// GNC_LEON2_STOP_AT=K stops (SIGSTOP) the guest process before the requests of tick K.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gnc/bridge/guest_session.hpp"
#include "gnc/bus/bus.hpp"
#include "gnc/guest/guest_tracker.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::bridge {

struct BridgeOptions {
  double reply_timeout_s = 15.0;
  std::uint32_t corrupt_every = 0;  // 0: no injection
  std::uint32_t stop_guest_at_tick = 0;  // 0: never
  std::string stats_path;  // written when the node is destroyed (JSON, LinkStats); empty: not written
  double slot_s = 0.0;     // real-time mode: a reply later than this after its request misses its slot
  double update_slot_s = 0.0;  // real-time mode: the same for an update reply
  bool keep_last_on_loss = false;  // guidance.leon2.on_guest_loss: keep_last_trajectory
  // The online update on the guest (guest_runs_update): the catalog file and how it reaches the
  // guest (the bridge factory chooses: memory for bare metal, the link otherwise).
  std::string catalog_file;
  wire::CatalogSource catalog_source = wire::CatalogSource::Link;
  std::uint32_t catalog_address = 0;
  double catalog_load_timeout_s = 300.0;  // decoding a 30 MB catalog on an emulated LEON2
};

// reply_timeout_s = half the scenario's transport.timeout_s (so the bridge, not the environment
// waiting for its command, reports a silent guest), the injections from the environment, and in
// real-time mode (simulation.realtime_factor > 0) slot_s = one tick of wall clock,
// 1 / (simulation.rate_hz * realtime_factor), update_slot_s = max(1, latency ticks) slot_s.
BridgeOptions bridge_options_from_env(const scenario::Scenario& s);

// True when the guest also runs the trajectory update (target leon2-qemu, mode sensitivity or
// predictor_corrector).
bool guest_runs_update(const scenario::Scenario& s);

class BridgeNode final : public nodes::Node {
 public:
  // Performs the handshake (guest Ready, TrackerSetup, SetupAck; with the update also the
  // UpdateSetup, catalog and nominal) before returning; throws std::runtime_error if it fails.
  // The scenario must not be in open-loop mode nor, with the update on the guest, asynchronous.
  BridgeNode(const scenario::Scenario& s, bus::Bus& bus, std::unique_ptr<GuestLink> link, BridgeOptions o);
  ~BridgeNode() override;
  msg::NodeId id() const override { return msg::NodeId::DragTracking; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;
  const LinkStats& stats() const { return session_.stats(); }

 private:
  void try_step();
  void run_update(std::uint32_t k, const msg::NavEstimate& nav);
  msg::BankCommand step(std::uint32_t k, double time_s, std::uint32_t announced, const msg::NavEstimate& nav);
  void lose_guest(std::uint32_t k, const std::string& why);
  void keep(const msg::ReferenceTrajectory& r);
  void publish_update(wire::UpdateReply reply);

  bus::Bus& bus_;
  BridgeOptions options_;
  GuestSession session_;
  wire::TrackerSetup setup_;
  bool update_role_ = false;
  bool guest_fallback_ = false;  // the hybrid: the guest's plan follows a rejected Theta reference
  std::uint32_t update_period_ = 0;
  std::uint32_t next_update_tick_ = 0;
  msg::ReferenceTrajectory nominal_;   // the guest's catalog nominal (update role)
  std::uint32_t refs_published_ = 0;   // update role: references published so far
  std::vector<msg::ReferenceTrajectory> known_;  // every reference seen, by seq (for the fallback)
  std::unique_ptr<guest::GuestTracker> fallback_;  // after the guest was lost
  std::uint32_t references_ = 0;       // relayed so far
  std::uint32_t max_ref_seq_ = 0;
  std::optional<msg::Tick> tick_;
  std::optional<msg::NavEstimate> nav_;
  std::uint32_t next_tick_ = 0;
  msg::BankCommand held_;  // last command published
  bool finished_ = false;
};

}  // namespace gnc::bridge
