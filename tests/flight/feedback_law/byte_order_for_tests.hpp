// Big-endian store used by the tests to forge headers (independent of the library's own).
#pragma once

#include <cstdint>

namespace gnc::feedback_law::test {

inline void put_u32(std::uint8_t* b, std::uint32_t v) {
  b[0] = static_cast<std::uint8_t>(v >> 24);
  b[1] = static_cast<std::uint8_t>(v >> 16);
  b[2] = static_cast<std::uint8_t>(v >> 8);
  b[3] = static_cast<std::uint8_t>(v);
}

}  // namespace gnc::feedback_law::test
