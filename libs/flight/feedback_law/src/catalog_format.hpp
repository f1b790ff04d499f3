// Constants of the on-disk catalog layout shared by encoder and decoder (docs/feedback_law.md).
#pragma once

#include <cstddef>
#include <cstdint>

namespace gnc::feedback_law::detail {

// magic u32, version u16, flags u16, payload size u64, CRC-32 of the payload u32
constexpr std::size_t kHeaderSize = 20;
constexpr std::uint16_t kFlagMultipliers = 1;  // references carry mu0, dmudp, dmudq

}  // namespace gnc::feedback_law::detail
