// The drag-tracking node as it runs on the LEON2 guest: frames in, frames out (wire format,
// gnc/wire/guest_messages.hpp). It does what nodes::DragTrackingNode does on the host, with the
// same guidance::DragTracker: references are stored by seq as they arrive; a StepRequest for
// tick k uses the newest valid reference with seq <= refs_published and valid_from_tick <= k
// (a new one is loaded with set_reference), and the command is recomputed every
// `every_ticks` ticks and held in between. Before TrackerSetup every request is answered with a
// Fault. No exceptions; the only allocations are in set-up and when a reference arrives.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::guidance_guest {

class GuestTracker {
 public:
  // heap_bytes: the guest's heap in use (reported to the host); nullptr: 0.
  explicit GuestTracker(std::uint32_t (*heap_bytes)() = nullptr) : heap_bytes_(heap_bytes) {}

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

  std::uint32_t (*heap_bytes_)();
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
};

}  // namespace gnc::guidance_guest
