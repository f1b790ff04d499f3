// The demo messages of the LEON2 test loop (pipe server, UART round trips) as payloads of the
// project's wire frames (libs/flight/wire: sync, type, length and its complement, big-endian payload,
// CRC-32):
//   request (type kRequest) = u32 seq, f64 x, f64 v, u32 steps   (damped oscillator initial state)
//   reply   (type kReply)   = u32 seq, f64 x, f64 v              (state after `steps` RK4 steps)
// A reply with seq 0 and no request is the guest's ready message.
#pragma once
#include <cstdint>
#include <vector>

#include "gnc/wire/bytes.hpp"
#include "gnc/wire/frame.hpp"

namespace leon2frame {

constexpr std::uint8_t kRequest = 0x40, kReply = 0x41;
constexpr int kRequestLen = 24;
constexpr int kReplyLen = 20;

struct Request {
  std::uint32_t seq = 0;
  double x = 0.0, v = 0.0;
  std::uint32_t steps = 0;
};
struct Reply {
  std::uint32_t seq = 0;
  double x = 0.0, v = 0.0;
};

inline std::vector<std::uint8_t> request_frame(const Request &q) {
  std::vector<std::uint8_t> p;
  gnc::wire::Writer w(p);
  w.u32(q.seq);
  w.f64(q.x);
  w.f64(q.v);
  w.u32(q.steps);
  return gnc::wire::encode_frame(kRequest, p);
}
inline std::vector<std::uint8_t> reply_frame(const Reply &r) {
  std::vector<std::uint8_t> p;
  gnc::wire::Writer w(p);
  w.u32(r.seq);
  w.f64(r.x);
  w.f64(r.v);
  return gnc::wire::encode_frame(kReply, p);
}
inline bool decode(const gnc::wire::Frame &f, Request *q) {
  gnc::wire::Reader r(f.payload.data(), f.payload.size());
  q->seq = r.u32();
  q->x = r.f64();
  q->v = r.f64();
  q->steps = r.u32();
  return f.type == kRequest && r.done();
}
inline bool decode(const gnc::wire::Frame &f, Reply *q) {
  gnc::wire::Reader r(f.payload.data(), f.payload.size());
  q->seq = r.u32();
  q->x = r.f64();
  q->v = r.f64();
  return f.type == kReply && r.done();
}

}  // namespace leon2frame
