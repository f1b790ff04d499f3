// LEON2 link frames (wire::FrameDecoder) and message decoders (guest_messages.hpp) on a raw byte
// stream, as either end of the link receives it: the frames and counts delivered do not depend
// on how the stream is cut into reads (all at once, or pieces of 1 to 16 bytes taken from the
// input), every byte is accounted for (delivered, skipped or still buffered), and every delivered
// payload is decoded as each message type: a decode that succeeds re-encodes to a payload that
// decodes again to the same encoding.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace {

using namespace gnc;

struct Run {
  std::vector<wire::Frame> frames;
  wire::DecoderCounts counts;
  std::size_t buffered = 0;
};

bool same(const wire::DecoderCounts& a, const wire::DecoderCounts& b) {
  return a.frames == b.frames && a.bad_crc == b.bad_crc && a.bad_length == b.bad_length &&
         a.skipped_bytes == b.skipped_bytes;
}

Run decode(const std::uint8_t* data, std::size_t size, bool in_pieces) {
  Run run;
  wire::FrameDecoder d;
  wire::Frame f;
  std::size_t at = 0;
  while (at < size) {
    const std::size_t n = in_pieces ? 1 + data[at] % 16 : size;
    const std::size_t k = n < size - at ? n : size - at;
    d.push(data + at, k);
    at += k;
    while (d.next(f)) run.frames.push_back(f);
  }
  run.counts = d.counts();
  run.buffered = d.buffered();
  return run;
}

template <class M>
void round_trip(const std::vector<std::uint8_t>& payload) {
  M m;
  if (!wire::decode(payload, m)) return;
  const std::vector<std::uint8_t> once = wire::encode(m);
  M back;
  fuzz::check(wire::decode(once, back), "a decoded message re-encodes to a payload that does not decode");
  fuzz::check(wire::encode(back) == once, "re-encoding a decoded message is not stable");
}

void decode_as_every_message(const std::vector<std::uint8_t>& p) {
  round_trip<wire::Ready>(p);
  round_trip<wire::TrackerSetup>(p);
  round_trip<wire::SetupAck>(p);
  round_trip<msg::ReferenceTrajectory>(p);
  round_trip<wire::StepRequest>(p);
  round_trip<wire::StepReply>(p);
  round_trip<wire::Fault>(p);
  round_trip<wire::UpdateSetup>(p);
  round_trip<wire::UpdateAck>(p);
  round_trip<wire::UpdateRequest>(p);
  round_trip<wire::UpdateReply>(p);
  round_trip<wire::DropReference>(p);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Run whole = decode(data, size, false);
  const Run pieces = decode(data, size, true);
  fuzz::check(same(whole.counts, pieces.counts) && whole.buffered == pieces.buffered &&
                  whole.frames.size() == pieces.frames.size(),
              "the decoder's result depends on how the stream is cut");
  std::size_t delivered = 0;
  for (std::size_t i = 0; i < whole.frames.size(); ++i) {
    const wire::Frame& a = whole.frames[i];
    fuzz::check(a.type == pieces.frames[i].type && a.payload == pieces.frames[i].payload,
                "the decoder delivers other frames when the stream is cut");
    fuzz::check(a.payload.size() <= wire::kMaxPayload, "a frame beyond kMaxPayload was delivered");
    delivered += a.payload.size() + wire::kOverheadBytes;
    decode_as_every_message(a.payload);
  }
  fuzz::check(whole.counts.frames == whole.frames.size(), "frames delivered and counted differ");
  fuzz::check(delivered + whole.counts.skipped_bytes + whole.buffered == size, "bytes lost by the decoder");
  return 0;
}
