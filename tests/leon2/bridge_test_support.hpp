// Shared by the processor-in-the-loop tests (bridge_test.cpp, bridge_update_test.cpp): the
// terminal-state comparison against the native run, a tool on PATH, a scoped environment
// variable, and the host build of the guest.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "gnc/msg/messages.hpp"

namespace gnc::leon2_test {

inline double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

// Largest relative difference of the terminal state (RunResult) of a against b.
inline double terminal_difference(const msg::RunResult& a, const msg::RunResult& b) {
  double d = 0.0;
  for (auto [x, y] : {std::pair{a.time_s, b.time_s}, {a.altitude_m, b.altitude_m}, {a.longitude_rad, b.longitude_rad},
                      {a.latitude_rad, b.latitude_rad}, {a.velocity_mps, b.velocity_mps},
                      {a.dynamic_pressure_pa, b.dynamic_pressure_pa}})
    d = std::max(d, rel(x, y));
  return d;
}

inline bool on_path(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// Sets an environment variable for its lifetime.
struct Env {
  Env(const char* k, const std::string& v) : key(k) { ::setenv(k, v.c_str(), 1); }
  ~Env() { ::unsetenv(key); }
  const char* key;
};

// GNC_LEON2_LINK of the host build of the guest (pipes, no QEMU).
inline std::string native_guest() { return std::string("native:") + GNC_BIN_DIR + "/gnc_guest_native"; }

}  // namespace gnc::leon2_test
