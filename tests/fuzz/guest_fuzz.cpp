// The LEON2 guest's frame handling (guest::GuestTracker, host build): the input is a
// host-to-guest byte stream (the seeds are streams captured from runs); every frame header in it
// gets its length complement and CRC-32 recomputed, so that mutated frames reach the message
// decoders and what the guest does with the messages (tracker set-up, references, steps, the
// online update with its catalog). The stream goes in pieces of 1 to 64 bytes, to the main loop or
// to the tracker pulling a catalog; everything the guest answers must be well-formed frames of
// the guest-to-host types that decode.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "gnc/guest/guest_tracker.hpp"
#include "gnc/wire/crc32.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace {

using namespace gnc;
using wire::MsgType;

// Recomputes the header check and CRC of every frame that fits in the stream.
std::vector<std::uint8_t> repaired(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> b(data, data + size);
  std::size_t i = 0;
  while (i + wire::kHeaderBytes <= b.size()) {
    if (b[i] == wire::kSync0 && b[i + 1] == wire::kSync1) {
      const std::size_t len = static_cast<std::size_t>(b[i + 3] << 8 | b[i + 4]);
      if (len <= wire::kMaxPayload && i + wire::kOverheadBytes + len <= b.size()) {
        b[i + 5] = static_cast<std::uint8_t>(~b[i + 3]);
        b[i + 6] = static_cast<std::uint8_t>(~b[i + 4]);
        const std::uint32_t crc = wire::crc32(b.data() + i + 2, wire::kHeaderBytes - 2 + len);
        for (int k = 0; k < 4; ++k)
          b[i + wire::kHeaderBytes + len + k] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
        i += wire::kOverheadBytes + len;
        continue;
      }
    }
    ++i;
  }
  return b;
}

template <class M>
void expect_decodes(const wire::Frame& f) {
  M m;
  fuzz::check(wire::decode(f.payload, m), "the guest sent a malformed frame of type " + std::to_string(f.type));
}

void check_reply(const wire::Frame& f) {
  switch (static_cast<MsgType>(f.type)) {
    case MsgType::SetupAck: return expect_decodes<wire::SetupAck>(f);
    case MsgType::StepReply: return expect_decodes<wire::StepReply>(f);
    case MsgType::UpdateAck: return expect_decodes<wire::UpdateAck>(f);
    case MsgType::UpdateReply: return expect_decodes<wire::UpdateReply>(f);
    case MsgType::Fault: return expect_decodes<wire::Fault>(f);
    default: fuzz::fail("the guest sent a frame of type " + std::to_string(f.type));
  }
}

// The link as the guest reads it: the stream in pieces of 1 to 64 bytes, from the main loop or
// from the tracker itself while it pulls a catalog (GuestTracker::LinkRead has no context).
struct Link {
  const std::vector<std::uint8_t>* stream = nullptr;
  std::size_t at = 0;
  std::size_t next(std::size_t most) {
    const std::vector<std::uint8_t>& s = *stream;
    std::size_t n = 1 + s[at] % 64;
    if (n > most) n = most;
    return n < s.size() - at ? n : s.size() - at;
  }
} link;

int read_link(std::uint8_t* p, int n) {
  if (link.at >= link.stream->size() || n <= 0) return 0;  // the link closed
  const std::size_t k = link.next(static_cast<std::size_t>(n));
  std::copy(link.stream->begin() + static_cast<std::ptrdiff_t>(link.at),
            link.stream->begin() + static_cast<std::ptrdiff_t>(link.at + k), p);
  link.at += k;
  return static_cast<int>(k);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> stream = repaired(data, size);
  link = Link{&stream, 0};
  guest::GuestTracker guest(nullptr, &read_link);
  std::vector<std::uint8_t> out = guest.ready_frame();
  std::uint8_t piece[64];
  for (int n; (n = read_link(piece, sizeof piece)) > 0;) guest.receive(piece, static_cast<std::size_t>(n), out);
  wire::FrameDecoder replies;
  replies.push(out.data(), out.size());
  wire::Frame f;
  fuzz::check(replies.next(f) && f.type == static_cast<std::uint8_t>(MsgType::Ready), "no Ready frame first");
  while (replies.next(f)) check_reply(f);
  fuzz::check(replies.buffered() == 0 && replies.counts().skipped_bytes == 0, "the guest sent bytes outside frames");
  return 0;
}
