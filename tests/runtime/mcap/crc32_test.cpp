// CRC-32 against the published check value and a bit-by-bit reference implementation.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "gnc/mcap/crc32.hpp"

namespace {

// Bit-at-a-time CRC-32 straight from the definition (reflected polynomial 0xEDB88320).
uint32_t crc32_bitwise(const std::vector<uint8_t>& d) {
  uint32_t c = 0xFFFFFFFFu;
  for (uint8_t b : d) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32, CheckValue) {
  const std::string s = "123456789";  // the CRC catalogue's check input for CRC-32/ISO-HDLC
  EXPECT_EQ(gnc::mcap::crc32(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0xCBF43926u);
  EXPECT_EQ(gnc::mcap::crc32(nullptr, 0), 0u);
}

TEST(Crc32, MatchesBitwiseAndIsIncremental) {
  std::mt19937_64 rng(7);
  for (size_t n : {1u, 7u, 8u, 9u, 63u, 1000u, 4099u}) {
    std::vector<uint8_t> d(n);
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    const uint32_t whole = gnc::mcap::crc32(d.data(), d.size());
    EXPECT_EQ(whole, crc32_bitwise(d)) << n;
    const size_t cut = n / 3;
    const uint32_t part = gnc::mcap::crc32_update(gnc::mcap::crc32(d.data(), cut),
                                                  d.data() + cut, n - cut);
    EXPECT_EQ(part, whole) << n;
  }
}

}  // namespace
