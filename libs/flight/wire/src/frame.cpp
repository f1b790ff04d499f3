#include "gnc/wire/frame.hpp"

#include "gnc/wire/bytes.hpp"
#include "gnc/wire/crc32.hpp"

namespace gnc::wire {

std::vector<std::uint8_t> encode_frame(std::uint8_t type, const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> f;
  if (payload.size() > kMaxPayload) return f;
  f.reserve(payload.size() + kOverheadBytes);
  Writer w(f);
  w.u8(kSync0);
  w.u8(kSync1);
  w.u8(type);
  w.u16(static_cast<std::uint16_t>(payload.size()));
  w.u16(static_cast<std::uint16_t>(~payload.size()));
  f.insert(f.end(), payload.begin(), payload.end());
  w.u32(crc32(f.data() + 2, f.size() - 2));
  return f;
}

void FrameDecoder::push(const std::uint8_t* p, std::size_t n) {
  if (start_ > 0 && start_ == buf_.size()) {
    buf_.clear();
    start_ = 0;
  } else if (start_ > 4096 && start_ * 2 > buf_.size()) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buf_.insert(buf_.end(), p, p + n);
}

void FrameDecoder::drop(std::size_t n) {
  start_ += n;
  counts_.skipped_bytes += static_cast<std::uint32_t>(n);
}

bool FrameDecoder::next(Frame& out) {
  for (;;) {
    // Skip to a sync pair (a lone 0x4C at the end may start one).
    while (buffered() >= 2 && !(buf_[start_] == kSync0 && buf_[start_ + 1] == kSync1)) drop(1);
    if (buffered() == 1 && buf_[start_] != kSync0) drop(1);
    if (buffered() < kHeaderBytes) return false;
    const std::uint8_t* h = buf_.data() + start_;
    const std::size_t len = static_cast<std::size_t>(h[3] << 8 | h[4]);
    const std::size_t check = static_cast<std::size_t>(h[5] << 8 | h[6]);
    if (len > kMaxPayload || (len ^ check) != 0xFFFFu) {
      ++counts_.bad_length;
      drop(1);  // resynchronise after the sync byte
      continue;
    }
    if (buffered() < kHeaderBytes + len + kCrcBytes) return false;
    Reader r(h + kHeaderBytes + len, kCrcBytes);
    if (r.u32() != crc32(h + 2, kHeaderBytes - 2 + len)) {
      ++counts_.bad_crc;
      drop(1);
      continue;
    }
    out.type = h[2];
    out.payload.assign(h + kHeaderBytes, h + kHeaderBytes + len);
    start_ += kHeaderBytes + len + kCrcBytes;
    ++counts_.frames;
    return true;
  }
}

}  // namespace gnc::wire
