// Host clock for Theta's timing breakdown: std::chrono::steady_clock in seconds (not for LEON2,
// which passes its own timer as a sensitivity::RealtimeClock).
#pragma once

#include <chrono>

#include "gnc/sensitivity/realtime_update.hpp"

namespace gnc::feedback_law {

inline double steady_seconds(void*) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline sensitivity::RealtimeClock host_clock() { return sensitivity::RealtimeClock{&steady_seconds, nullptr}; }

}  // namespace gnc::feedback_law
