// Internal: seconds as a Fast DDS duration and as a steady_clock duration (negative: 0;
// clamped to 1e6 s so that an "infinite" timeout cannot overflow).
#pragma once

#include <fastdds/rtps/common/Time_t.h>

#include <algorithm>
#include <chrono>
#include <cstdint>

namespace gnc::dds::detail {

inline double clamp_seconds(double s) { return s > 0.0 ? std::min(s, 1e6) : 0.0; }

inline eprosima::fastrtps::Duration_t dds_duration(double s) {
  s = clamp_seconds(s);
  const auto whole = static_cast<int32_t>(s);
  return eprosima::fastrtps::Duration_t(whole, static_cast<uint32_t>((s - whole) * 1e9));
}

inline std::chrono::steady_clock::duration steady_duration(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(clamp_seconds(s)));
}

}  // namespace gnc::dds::detail
