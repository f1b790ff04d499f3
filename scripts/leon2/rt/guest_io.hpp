// Helpers of the guest programs' main loops (scripts/leon2/guest, scripts/leon2/guest_bench)
// over the run-time's console (leon2_rt.h): the heap in use and a write of a whole buffer.
// Header-only: the guest images and the host build of the guest (tests/leon2 host_console.c)
// include it alike.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <vector>

#include "leon2_rt.h"

extern "C" void leon2_heap_bounds(char** lo, char** hi);

namespace leon2 {

// Bytes of the heap handed out by sbrk so far (the high-water mark: newlib's nano-malloc never
// returns memory to sbrk).
inline std::uint32_t heap_in_use() {
  char *lo = nullptr, *hi = nullptr;
  leon2_heap_bounds(&lo, &hi);
  return static_cast<std::uint32_t>(static_cast<char*>(sbrk(0)) - lo);
}

// Writes all of b to the console; stops early only when the link closes.
inline void write_all(const std::vector<std::uint8_t>& b) {
  std::size_t done = 0;
  while (done < b.size()) {
    const int n = leon2_write(b.data() + done, static_cast<int>(b.size() - done));
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The console read as a GuestTracker::LinkRead.
inline int read_link(std::uint8_t* p, int n) { return leon2_read(p, n); }

}  // namespace leon2
