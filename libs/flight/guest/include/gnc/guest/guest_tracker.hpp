// The drag-tracking node as it runs on the LEON2 guest: frames in, frames out (wire format,
// gnc/wire/guest_messages.hpp). It does what nodes::DragTrackingNode does on the host, with the
// same guidance::DragTracker: references are stored by seq as they arrive; a StepRequest for
// tick k uses the newest valid reference with seq <= refs_published and valid_from_tick <= k
// (a new one is loaded with set_reference), and the command is recomputed every
// `every_ticks` ticks and held in between. Before TrackerSetup every request is answered with a
// Fault. No exceptions; the only allocations are in set-up and when a reference arrives.
// With UpdateSetup it also does the trajectory-update node's job (online_update.hpp, mode
// sensitivity): it decodes the catalog (from guest memory, or from the CatalogChunk frames that
// follow the set-up, pulled through `read_link` while the streaming decoder asks for bytes:
// the guest never holds the catalog file), answers UpdateAck and the nominal (seq 1, valid from
// tick 0), and on UpdateRequest(k) for the update tick k = n period runs Theta and answers the
// reference with seq + 1, computed_tick k, valid_from_tick k + latency, which its own tracker
// stores as if the host had relayed it. A request for another tick is answered with a Fault.
// With PredictorSetup it runs the predictor-corrector (trajectory_update/predictor_corrector.hpp,
// the native node's class): role Planner (mode predictor_corrector) answers UpdateAck and the
// plan from the nominal entry (seq 1, valid from tick 0), then one plan per update tick; role
// Fallback (the hybrid, after UpdateSetup) plans from the nominal entry without answering it,
// re-plans on every update after Theta and answers the plan as a second reference when Theta
// rejected.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/trajectory_update/online_update.hpp"
#include "gnc/trajectory_update/predictor_corrector.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::guest {

class GuestTracker {
 public:
  // Reads up to n bytes from the link into p (blocking); <= 0: the link closed.
  using LinkRead = int (*)(std::uint8_t* p, int n);

  // heap_bytes: the guest's heap in use (reported to the host); nullptr: 0. read_link: where
  // the catalog's CatalogChunk frames come from when the bytes received so far end inside the
  // catalog (nullptr: only what receive() was given).
  explicit GuestTracker(std::uint32_t (*heap_bytes)() = nullptr, LinkRead read_link = nullptr)
      : heap_bytes_(heap_bytes), read_link_(read_link) {}

  // The Ready frame the guest sends first.
  std::vector<std::uint8_t> ready_frame() const;

  // Feeds received bytes; appends the reply frames (if any) to `out`.
  void receive(const std::uint8_t* p, std::size_t n, std::vector<std::uint8_t>& out);

  // Link health: the decoder's counts and the payloads refused.
  wire::GuestCounts counts() const;

 private:
  void on_frame(const wire::Frame& f, std::vector<std::uint8_t>& out);
  void store(msg::ReferenceTrajectory&& r);
  void on_setup(const wire::TrackerSetup& s, std::vector<std::uint8_t>& out);
  msg::BankCommand step(const wire::StepRequest& q);
  void fault(std::uint8_t code, const char* text, std::vector<std::uint8_t>& out) const;
  std::uint32_t heap() const { return heap_bytes_ ? heap_bytes_() : 0; }
  void on_update_setup(const wire::UpdateSetup& s, std::vector<std::uint8_t>& out);
  wire::UpdateAck load_update(const wire::UpdateSetup& s);
  void on_update(const wire::UpdateRequest& q, std::vector<std::uint8_t>& out);
  void on_predictor_setup(const wire::PredictorSetup& s, std::vector<std::uint8_t>& out);
  wire::UpdateAck load_predictor(const wire::PredictorSetup& s);
  void reply_reference(msg::ReferenceTrajectory r, std::vector<std::uint8_t>& out);
  static std::size_t pull_catalog(void* self, std::uint8_t* buffer, std::size_t n);

  std::uint32_t (*heap_bytes_)();
  LinkRead read_link_;
  guidance::GuidanceModel model_;  // of the tracker set-up (also the entry problem's model)
  guidance::DragTrackerConfig config_;  // of the tracker set-up (also the predictor's lateral one)
  wire::FrameDecoder decoder_;
  wire::Frame frame_;
  std::uint32_t malformed_ = 0;
  std::unique_ptr<guidance::DragTracker> tracker_;
  std::uint32_t every_ticks_ = 1;
  // By increasing seq (a vector: std::map needs libstdc++'s compiled tree code, not linked on
  // the guest).
  std::vector<msg::ReferenceTrajectory> references_;
  std::uint32_t active_seq_ = 0;
  msg::BankCommand held_;
  // The online update (after UpdateSetup).
  std::unique_ptr<feedback_law::Catalog> catalog_;
  std::unique_ptr<trajectory_update::OnlineUpdate> update_;
  std::uint32_t update_period_ = 0, update_latency_ = 0, next_update_tick_ = 0, refs_made_ = 0;
  // The predictor-corrector (after PredictorSetup): the update itself, or Theta's fallback.
  std::unique_ptr<trajectory_update::PredictorCorrector> planner_;
  bool planner_is_fallback_ = false;
  std::uint32_t catalog_left_ = 0;  // bytes of the catalog still to come over the link
  wire::Frame chunk_;
  std::size_t chunk_pos_ = 0;
};

}  // namespace gnc::guest
