// One conversation with the guidance guest over a GuestLink: frames out (with optional
// corrupt-frame injection), frames in through the streaming decoder (damaged frames dropped and
// counted), the handshake (Ready, TrackerSetup, SetupAck), one step (StepRequest ->
// StepReply), and the online update (UpdateSetup + catalog -> UpdateAck + nominal;
// UpdateRequest -> UpdateReply). Used by the bridge node and by `gnc bench leon2`.
// Faults throw std::runtime_error naming what was awaited, the guest process state and the link.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "gnc/bridge/guest_link.hpp"
#include "gnc/bridge/link_stats.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bridge {

class GuestSession {
 public:
  // reply_timeout_s: how long receive() waits; corrupt_every: every Nth frame sent is preceded
  // by a damaged copy, alternately with a bad CRC and a bad length (0: none).
  GuestSession(std::unique_ptr<GuestLink> link, double reply_timeout_s, std::uint32_t corrupt_every = 0);

  // Waits for Ready, sends the set-up, waits for its SetupAck (refusals throw).
  void handshake(const wire::TrackerSetup& setup);
  void send(wire::MsgType t, const std::vector<std::uint8_t>& payload);
  // The next valid frame that is not a Fault (a Fault throws with its text).
  wire::Frame receive(const std::string& what);
  // Sends the request and returns the guest's reply for that tick.
  wire::StepReply step(const wire::StepRequest& q);

  // The online update's set-up: sends `u` and, for CatalogSource::Link, the bytes of
  // catalog_file in CatalogChunk frames; waits (at least load_timeout_s) for the UpdateAck
  // (refusals throw with the guest's text) and returns the guest's nominal reference (seq 1).
  msg::ReferenceTrajectory setup_update(const wire::UpdateSetup& u, const std::string& catalog_file,
                                        double load_timeout_s);
  // The predictor-corrector's set-up: sends `p`, waits for the UpdateAck (refusals throw with
  // the guest's text) and for role Planner returns the guest's first plan (seq 1).
  std::optional<msg::ReferenceTrajectory> setup_predictor(const wire::PredictorSetup& p);
  // Sends the request and returns the guest's reference computed at that tick.
  wire::UpdateReply update(const wire::UpdateRequest& q);
  // The next reference the guest computed at tick (the hybrid's fallback plan after Theta's
  // rejected one), timed from the last request.
  wire::UpdateReply next_update_reply(std::uint32_t tick);
  // Real-time mode: an update whose round trip exceeds slot_s misses its slot (0: off).
  void set_update_slot(double slot_s) { stats_.update_slot_s = slot_s; }
  bool last_update_missed_slot() const { return last_update_missed_; }
  double last_update_s() const { return last_update_s_; }
  void drop_reference(std::uint32_t seq);
  LinkStats& mutable_stats() { return stats_; }

  // Real-time mode: a step whose round trip exceeds slot_s is counted as a slot miss (0: off).
  void set_slot(double slot_s) { stats_.slot_s = slot_s; }
  bool last_step_missed_slot() const { return last_missed_; }

  [[noreturn]] void fail(const std::string& what);
  GuestLink& link() { return *link_; }
  const LinkStats& stats() const { return stats_; }

 private:
  std::unique_ptr<GuestLink> link_;
  double reply_timeout_s_;
  std::uint32_t corrupt_every_;
  wire::FrameDecoder decoder_;
  LinkStats stats_;
  bool last_missed_ = false;
  bool last_update_missed_ = false;
  double last_update_s_ = 0.0;
  std::chrono::steady_clock::time_point update_sent_;  // of the last UpdateRequest
};

}  // namespace gnc::bridge
