// CRC-32 of the wire frames: the IEEE 802.3 / zlib polynomial, reflected (0xEDB88320), initial
// value and final xor 0xFFFFFFFF. Check value: crc32("123456789") = 0xCBF43926.
// Chosen over CRC-16-CCITT because frames reach ~40 KB (a reference trajectory): CRC-16's
// error-detection guarantees (Hamming distance 4) hold only up to 4 KB, CRC-32's up to ~11 KB
// at distance 4 and all burst errors up to 32 bits at any length.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gnc::wire {

// crc32 of p[0..n); pass a previous result as `crc` to continue over several pieces.
std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t crc = 0);

}  // namespace gnc::wire
