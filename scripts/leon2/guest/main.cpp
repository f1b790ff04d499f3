// The LEON2 guidance guest: the drag-tracking node and, when the host sends the update set-up,
// the trajectory-update node's online update, over the console link (APBUART in bare metal,
// stdin/stdout in user mode; leon2_rt.h). Sends Ready, then answers frames
// (gnc/guest/guest_tracker.hpp) until the link closes. Each batch of received bytes is
// bracketed by the instruction-counting markers (scripts/leon2/run.sh --count).
#include <cstdint>
#include <vector>

#include "gnc/guest/guest_tracker.hpp"
#include "guest_io.hpp"

int main() {
  static gnc::guest::GuestTracker guest(&leon2::heap_in_use, &leon2::read_link);
  leon2::write_all(guest.ready_frame());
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
    if (!out.empty()) leon2::write_all(out);
  }
}
