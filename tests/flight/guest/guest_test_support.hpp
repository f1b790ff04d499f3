// Shared by the guest tests: feeding bytes to a host build of the guest and reading its frames
// back (and what the wire tests share, wire_test_support.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "../wire/wire_test_support.hpp"
#include "gnc/guest/guest_tracker.hpp"

namespace gnc::wire_test {

// The frames the guest answers to `bytes`.
inline std::vector<wire::Frame> feed(guest::GuestTracker& g, const std::vector<std::uint8_t>& bytes) {
  std::vector<std::uint8_t> out;
  g.receive(bytes.data(), bytes.size(), out);
  return frames_of(out);
}

}  // namespace gnc::wire_test
