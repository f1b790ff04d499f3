// LEON2 user-mode test loop: sends a ready frame, then answers every framed request read from
// stdin (frame.hpp, libs/flight/wire frames) with the RK4 result of the damped oscillator; exits 0 at
// end of input, 1 on a damaged or malformed frame. Each evaluation is bracketed by the instruction-counting markers.
#include "demo_workload.hpp"
#include "frame.hpp"
#include "leon2_rt.h"

namespace {

void send(const std::vector<std::uint8_t> &b) { leon2_write(b.data(), static_cast<int>(b.size())); }

}  // namespace

int main() {
  send(leon2frame::reply_frame({0, 0.0, 0.0}));  // ready
  gnc::wire::FrameDecoder decoder;
  gnc::wire::Frame f;
  std::uint8_t buf[256];
  for (;;) {
    const int got = leon2_read(buf, static_cast<int>(sizeof buf));
    if (got <= 0) return 0;
    decoder.push(buf, static_cast<std::size_t>(got));
    while (decoder.next(f)) {
      leon2frame::Request q;
      if (!leon2frame::decode(f, &q)) return 1;
      leon2_mark_begin();
      const leon2demo::Osc s = leon2demo::rk4_oscillator({q.x, q.v}, 2.0, 0.05, 0.01, static_cast<int>(q.steps));
      leon2_mark_end();
      send(leon2frame::reply_frame({q.seq, s.x, s.v}));
    }
    if (decoder.counts().bad_crc + decoder.counts().bad_length > 0) return 1;
  }
}
