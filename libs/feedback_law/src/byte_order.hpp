// Big-endian packing of integers and IEEE doubles by shifts (independent of the host byte
// order); doubles travel bit-exactly through their 64-bit pattern.
#pragma once

#include <cstdint>
#include <cstring>

namespace gnc::feedback_law::detail {

inline void put_u64(std::uint8_t* b, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (56 - 8 * i));
}
inline void put_u32(std::uint8_t* b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
inline void put_u16(std::uint8_t* b, std::uint16_t v) {
  b[0] = static_cast<std::uint8_t>(v >> 8);
  b[1] = static_cast<std::uint8_t>(v);
}
inline std::uint64_t get_u64(const std::uint8_t* b) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | b[i];
  return v;
}
inline std::uint32_t get_u32(const std::uint8_t* b) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | b[i];
  return v;
}
inline std::uint16_t get_u16(const std::uint8_t* b) {
  return static_cast<std::uint16_t>((b[0] << 8) | b[1]);
}
inline std::uint64_t bits_of(double d) {
  std::uint64_t v;
  std::memcpy(&v, &d, sizeof v);
  return v;
}
inline double double_of(std::uint64_t v) {
  double d;
  std::memcpy(&d, &v, sizeof d);
  return d;
}

}  // namespace gnc::feedback_law::detail
