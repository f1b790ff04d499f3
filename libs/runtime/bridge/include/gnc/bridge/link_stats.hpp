// What the bridge counts on the guest link, for the run's summary (summary.json "leon2_link").
#pragma once

#include <cstdint>
#include <string>

#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace gnc::bridge {

struct LinkStats {
  std::string link;                // the guest's command line
  std::uint32_t frames_sent = 0;
  std::uint64_t bytes_sent = 0;
  std::uint32_t corrupt_injected = 0;  // damaged copies sent (fault injection)
  wire::DecoderCounts host;        // frames from the guest as decoded by the bridge
  std::uint32_t host_malformed = 0;  // valid frames with a payload the bridge refused
  wire::GuestCounts guest;         // the guest's own counts (last StepReply)
  std::uint32_t guest_heap_start = 0, guest_heap_setup = 0;  // heap in use at Ready, after set-up
  std::uint32_t steps = 0;
  double slot_s = 0.0;             // real-time mode: wall-clock slot of a step (0: not real time)
  std::uint32_t slot_misses = 0;   // replies later than their slot (the held command was used)
  double round_trip_total_s = 0.0, round_trip_max_s = 0.0;  // StepRequest -> StepReply, wall clock
  // The online update on the guest (trajectory-update mode sensitivity; else all zero).
  std::string catalog_file;        // the catalog the guest decoded
  std::string catalog_source;      // "link" (CatalogChunk frames) or "memory" (QEMU loader)
  std::uint64_t catalog_bytes = 0;
  std::uint32_t catalog_references = 0;
  std::uint32_t guest_heap_catalog = 0;  // heap in use after decoding the catalog
  double catalog_load_s = 0.0;     // UpdateSetup -> UpdateAck, wall clock
  std::uint32_t updates = 0;       // UpdateRequest -> UpdateReply exchanges
  double update_slot_s = 0.0;      // real-time mode: wall-clock slot of an update (0: not real time)
  std::uint32_t update_slot_misses = 0;  // updates later than their slot (published rejected, dropped on the guest)
  double update_total_s = 0.0, update_max_s = 0.0;  // UpdateRequest -> UpdateReply, wall clock
  // guidance.leon2.on_guest_loss: keep_last_trajectory: the tick at which the guest was lost and
  // the bridge went on tracking natively (0: never), and why.
  std::uint32_t guest_lost_at_tick = 0;
  std::string guest_lost_reason;
};

std::string to_json(const LinkStats& s);  // one JSON object

}  // namespace gnc::bridge
