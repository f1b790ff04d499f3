// The text of `gnc bag info FILE`, in the manner of `ros2 bag info`:
//
//   Files:             run.mcap
//   Bag size:          1.2 MiB
//   Storage id:        mcap
//   Profile:           (none)
//   Library:           gnc-mcap 0.2
//   Duration:          12.300000000s
//   Start:             2026-12-12 12:00:00.000000000 UTC (1765540800.000000000)
//   End:               2026-12-12 12:00:12.300000000 UTC (1765540812.300000000)
//   Messages:          1230
//   Chunks:            3 (zstd: 3)
//   Topic information: Topic: /gnc/tick | Type: gnc::msg::Tick | Count: 123 | Serialization Format: cdr
//                      Topic: ...
#pragma once

#include <cstdint>
#include <string>

#include "gnc/mcap/reader.hpp"

namespace gnc::mcap {

// Seconds since the Unix epoch as "YYYY-MM-DD hh:mm:ss.nnnnnnnnn UTC (s.nnnnnnnnn)".
std::string format_time_ns(uint64_t ns);
// 1536 -> "1.5 KiB".
std::string format_bytes(uint64_t bytes);

std::string info_text(const Reader& reader);

}  // namespace gnc::mcap
