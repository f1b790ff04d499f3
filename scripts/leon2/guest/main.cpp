// The LEON2 guidance guest: the drag-tracking node over the console link (APBUART in bare
// metal, stdin/stdout in user mode; leon2_rt.h). Sends Ready, then answers frames
// (gnc/guidance_guest/guest_tracker.hpp) until the link closes. Each batch of received bytes is
// bracketed by the instruction-counting markers (scripts/leon2/run.sh --count).
#include <unistd.h>

#include <cstdint>
#include <vector>

#include "gnc/guidance_guest/guest_tracker.hpp"
#include "leon2_rt.h"

extern "C" void leon2_heap_bounds(char** lo, char** hi);

namespace {

std::uint32_t heap_in_use() {
  char *lo = nullptr, *hi = nullptr;
  leon2_heap_bounds(&lo, &hi);
  return static_cast<std::uint32_t>(static_cast<char*>(sbrk(0)) - lo);
}

void write_all(const std::vector<std::uint8_t>& b) {
  std::size_t done = 0;
  while (done < b.size()) {
    const int n = leon2_write(b.data() + done, static_cast<int>(b.size() - done));
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

int main() {
  static gnc::guidance_guest::GuestTracker guest(&heap_in_use);
  write_all(guest.ready_frame());
  std::vector<std::uint8_t> out;
  out.reserve(4096);
  static std::uint8_t buf[1024];
  for (;;) {
    const int n = leon2_read(buf, static_cast<int>(sizeof buf));
    if (n <= 0) return 0;
    out.clear();
    leon2_mark_begin();
    guest.receive(buf, static_cast<std::size_t>(n), out);
    leon2_mark_end();
    if (!out.empty()) write_all(out);
  }
}
