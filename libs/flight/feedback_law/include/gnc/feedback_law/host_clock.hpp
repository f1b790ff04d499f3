// Host clocks for Theta's timing breakdown, in seconds (not for LEON2, which passes its own
// timer as a sensitivity::RealtimeClock).
#pragma once

#include <time.h>

#include <chrono>

#include "gnc/sensitivity/realtime_update.hpp"

namespace gnc::feedback_law {

inline double steady_seconds(void*) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline sensitivity::RealtimeClock host_clock() { return sensitivity::RealtimeClock{&steady_seconds, nullptr}; }

// CPU time of the calling thread (POSIX CLOCK_THREAD_CPUTIME_ID): excludes time the thread
// spends preempted, for benchmarks on a loaded machine.
inline double thread_cpu_seconds(void*) {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline sensitivity::RealtimeClock thread_cpu_clock() { return sensitivity::RealtimeClock{&thread_cpu_seconds, nullptr}; }

}  // namespace gnc::feedback_law
