// LEON2 user-mode test loop: sends a ready frame, then answers every framed request read from
// stdin (frame.hpp) with the RK4 result of the damped oscillator; exits 0 at end of input,
// 1 on a malformed frame. Each evaluation is bracketed by the instruction-counting markers.
#include "demo_workload.hpp"
#include "frame.hpp"
#include "leon2_rt.h"

namespace {

bool read_all(std::uint8_t *p, int n) {
  while (n > 0) {
    int got = leon2_read(p, n);
    if (got <= 0) return false;
    p += got;
    n -= got;
  }
  return true;
}

void reply(std::uint32_t seq, double x, double v) {
  std::uint8_t out[leon2frame::kHeader + leon2frame::kReplyLen];
  leon2frame::put_header(out, leon2frame::kReplyLen);
  leon2frame::put_u32(out + 4, seq);
  leon2frame::put_f64(out + 8, x);
  leon2frame::put_f64(out + 16, v);
  leon2_write(out, static_cast<int>(sizeof out));
}

}  // namespace

int main() {
  reply(0, 0.0, 0.0);  // ready
  std::uint8_t hdr[leon2frame::kHeader], req[leon2frame::kRequestLen];
  while (read_all(hdr, leon2frame::kHeader)) {
    if (hdr[0] != leon2frame::kMagic0 || hdr[1] != leon2frame::kMagic1 ||
        leon2frame::get_u16(hdr + 2) != leon2frame::kRequestLen || !read_all(req, leon2frame::kRequestLen))
      return 1;
    const std::uint32_t seq = leon2frame::get_u32(req);
    const leon2demo::Osc s0{leon2frame::get_f64(req + 4), leon2frame::get_f64(req + 12)};
    const int steps = static_cast<int>(leon2frame::get_u32(req + 20));
    leon2_mark_begin();
    const leon2demo::Osc s = leon2demo::rk4_oscillator(s0, 2.0, 0.05, 0.01, steps);
    leon2_mark_end();
    reply(seq, s.x, s.v);
  }
  return 0;
}
