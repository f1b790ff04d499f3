// Framing of the guest-host pipe/UART link used by the LEON2 test loop: big-endian (SPARC is
// big-endian, and the wire format is defined that way on every side), packed with shifts.
//   frame   = magic 0x4C 0x32 ('L2'), u16 payload length, payload
//   request = u32 seq, f64 x, f64 v, u32 steps   (damped oscillator initial state)
//   reply   = u32 seq, f64 x, f64 v              (state after `steps` RK4 steps)
// A reply with seq 0 and no request is the guest's ready message.
#pragma once
#include <cstdint>
#include <cstring>

namespace leon2frame {

constexpr std::uint8_t kMagic0 = 0x4C, kMagic1 = 0x32;
constexpr int kHeader = 4;
constexpr int kRequestLen = 24;
constexpr int kReplyLen = 20;

inline void put_u16(std::uint8_t *p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}
inline void put_u32(std::uint8_t *p, std::uint32_t v) {
  for (int i = 0; i < 4; i++) p[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
inline void put_f64(std::uint8_t *p, double d) {
  std::uint64_t v;
  std::memcpy(&v, &d, 8);
  for (int i = 0; i < 8; i++) p[i] = static_cast<std::uint8_t>(v >> (56 - 8 * i));
}
inline std::uint16_t get_u16(const std::uint8_t *p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }
inline std::uint32_t get_u32(const std::uint8_t *p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; i++) v = v << 8 | p[i];
  return v;
}
inline double get_f64(const std::uint8_t *p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; i++) v = v << 8 | p[i];
  double d;
  std::memcpy(&d, &v, 8);
  return d;
}
inline void put_header(std::uint8_t *p, std::uint16_t len) {
  p[0] = kMagic0;
  p[1] = kMagic1;
  put_u16(p + 2, len);
}

}  // namespace leon2frame
