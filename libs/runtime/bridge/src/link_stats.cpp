#include "gnc/bridge/link_stats.hpp"

#include <nlohmann/json.hpp>

namespace gnc::bridge {

std::string to_json(const LinkStats& s) {
  nlohmann::ordered_json j;
  j["link"] = s.link;
  j["frames_sent"] = s.frames_sent;
  j["bytes_sent"] = s.bytes_sent;
  j["corrupt_injected"] = s.corrupt_injected;
  j["host_frames_received"] = s.host.frames;
  j["host_dropped_bad_crc"] = s.host.bad_crc;
  j["host_dropped_bad_length"] = s.host.bad_length;
  j["host_skipped_bytes"] = s.host.skipped_bytes;
  j["host_malformed"] = s.host_malformed;
  j["guest_frames_received"] = s.guest.frames;
  j["guest_dropped_bad_crc"] = s.guest.bad_crc;
  j["guest_dropped_bad_length"] = s.guest.bad_length;
  j["guest_malformed"] = s.guest.malformed;
  j["guest_heap_bytes_start"] = s.guest_heap_start;
  j["guest_heap_bytes_setup"] = s.guest_heap_setup;
  j["guest_heap_bytes_end"] = s.guest.heap_bytes;
  j["steps"] = s.steps;
  j["slot_ms"] = 1e3 * s.slot_s;
  j["slot_misses"] = s.slot_misses;
  j["round_trip_mean_ms"] = s.steps ? 1e3 * s.round_trip_total_s / s.steps : 0.0;
  j["round_trip_max_ms"] = 1e3 * s.round_trip_max_s;
  if (s.updates || !s.catalog_file.empty()) {
    j["catalog_file"] = s.catalog_file;
    j["catalog_source"] = s.catalog_source;
    j["catalog_bytes"] = s.catalog_bytes;
    j["catalog_references"] = s.catalog_references;
    j["guest_heap_bytes_catalog"] = s.guest_heap_catalog;
    j["catalog_load_s"] = s.catalog_load_s;
    j["updates"] = s.updates;
    j["update_slot_ms"] = 1e3 * s.update_slot_s;
    j["update_slot_misses"] = s.update_slot_misses;
    j["update_mean_ms"] = s.updates ? 1e3 * s.update_total_s / s.updates : 0.0;
    j["update_max_ms"] = 1e3 * s.update_max_s;
  }
  j["guest_lost_at_tick"] = s.guest_lost_at_tick;
  if (!s.guest_lost_reason.empty()) j["guest_lost_reason"] = s.guest_lost_reason;
  return j.dump();
}

}  // namespace gnc::bridge
