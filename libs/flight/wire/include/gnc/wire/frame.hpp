// Frames of the guest-host link (UART or pipe), all fields big-endian:
//   offset 0  sync     0x4C 0x32 ('L' '2')
//          2  type     u8 (guest_messages.hpp)
//          3  length   u16, payload bytes, at most kMaxPayload
//          5  ~length  u16, the ones' complement of length (a header check)
//          7  payload  `length` bytes
//     7+len   crc      u32, CRC-32 (crc32.hpp) of type, lengths and payload (bytes 2 .. 7+len)
// One link carries text (a guest's fatal message) and frames: the decoder skips bytes until a
// sync pair. A frame whose length exceeds kMaxPayload or whose CRC does not match is dropped
// and counted, never delivered; the decoder then resynchronises from the byte after the
// rejected sync pair, so a frame hidden inside a damaged one is still found. A damaged length
// that stays within kMaxPayload makes the decoder wait for that many bytes before it can
// reject the frame: the link's reply timeout covers that case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gnc::wire {

constexpr std::uint8_t kSync0 = 0x4C, kSync1 = 0x32;
constexpr std::size_t kHeaderBytes = 7, kCrcBytes = 4, kOverheadBytes = kHeaderBytes + kCrcBytes;
constexpr std::size_t kMaxPayload = 60000;

// The bytes of one frame; payload.size() must be <= kMaxPayload (else an empty vector).
std::vector<std::uint8_t> encode_frame(std::uint8_t type, const std::vector<std::uint8_t>& payload);

struct Frame {
  std::uint8_t type = 0;
  std::vector<std::uint8_t> payload;
};

struct DecoderCounts {
  std::uint32_t frames = 0;        // delivered
  std::uint32_t bad_crc = 0;       // dropped: CRC mismatch
  std::uint32_t bad_length = 0;    // dropped: length above kMaxPayload or not matching its complement
  std::uint32_t skipped_bytes = 0; // bytes outside any delivered frame (noise, text, dropped frames)
};

class FrameDecoder {
 public:
  // Appends received bytes.
  void push(const std::uint8_t* p, std::size_t n);
  // Takes the next complete, valid frame (true) or returns false when more bytes are needed.
  bool next(Frame& out);
  const DecoderCounts& counts() const { return counts_; }
  std::size_t buffered() const { return buf_.size() - start_; }

 private:
  void drop(std::size_t n);
  std::vector<std::uint8_t> buf_;
  std::size_t start_ = 0;
  DecoderCounts counts_;
};

}  // namespace gnc::wire
