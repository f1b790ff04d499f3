// CRC-32 as MCAP uses it (ISO-HDLC / zlib: reflected polynomial 0xEDB88320, initial value and
// final XOR 0xFFFFFFFF). Incremental: crc32_update(crc32_update(0, a), b) == crc32(a + b).
#pragma once

#include <cstddef>
#include <cstdint>

namespace gnc::mcap {

uint32_t crc32_update(uint32_t crc, const uint8_t* data, size_t size);
inline uint32_t crc32(const uint8_t* data, size_t size) { return crc32_update(0, data, size); }

}  // namespace gnc::mcap
