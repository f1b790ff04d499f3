// CRC-32 against the published check value and a bitwise reference.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "gnc/wire/crc32.hpp"

using gnc::wire::crc32;

TEST(Crc32, CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);  // IEEE 802.3 check
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

// Bit-at-a-time definition (no table): the independent reference.
std::uint32_t crc32_bitwise(const std::vector<std::uint8_t>& d) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::uint8_t b : d) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32, MatchesBitwiseAndContinues) {
  std::mt19937_64 rng(7);
  for (int n : {1, 2, 3, 17, 256, 4099}) {
    std::vector<std::uint8_t> d(static_cast<std::size_t>(n));
    for (auto& b : d) b = static_cast<std::uint8_t>(rng());
    EXPECT_EQ(crc32(d.data(), d.size()), crc32_bitwise(d)) << n;
    const std::size_t half = d.size() / 2;
    EXPECT_EQ(crc32(d.data() + half, d.size() - half, crc32(d.data(), half)), crc32_bitwise(d)) << n;
  }
}
