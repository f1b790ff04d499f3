// Chunk compression as MCAP defines it: "" (none), "lz4" (an LZ4 frame, not a raw block) and
// "zstd" (one or more Zstandard frames).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/mcap/records.hpp"

namespace gnc::mcap {

// Largest uncompressed chunk a reader accepts (a limit against corrupt size fields).
inline constexpr uint64_t kMaxChunkBytes = uint64_t(256) << 20;

// `level` 0 takes the default: zstd level 1, lz4 acceleration 1 (fast mode).
std::vector<uint8_t> compress(Compression c, int level, const uint8_t* src, size_t size);

// Decompresses chunk records to exactly `uncompressed_size` bytes. Checks the size against
// kMaxChunkBytes and against the size the frame declares before allocating. Errors throw
// Error("FILE: offset N: ...").
std::vector<uint8_t> decompress(const std::string& compression, const uint8_t* src, size_t size,
                                uint64_t uncompressed_size, const std::string& file,
                                uint64_t offset);

}  // namespace gnc::mcap
