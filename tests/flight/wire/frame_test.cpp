// Frames: hand-written big-endian layout, round trip, bad CRC and bad length dropped and
// counted, resynchronisation after garbage, and a seeded fuzz of damaged streams.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "gnc/wire/bytes.hpp"
#include "gnc/wire/crc32.hpp"
#include "gnc/wire/frame.hpp"

using namespace gnc::wire;
using Bytes = std::vector<std::uint8_t>;

namespace {
Bytes decode_all(FrameDecoder& d, const Bytes& in, std::vector<Frame>* frames) {
  d.push(in.data(), in.size());
  Frame f;
  Bytes types;
  while (d.next(f)) {
    types.push_back(f.type);
    if (frames) frames->push_back(f);
  }
  return types;
}
}  // namespace

TEST(Frame, LayoutByHand) {
  const Bytes f = encode_frame(0x31, {0xDE, 0xAD, 0xBE});
  // sync, type, length 3 and its complement (big-endian), payload, CRC-32 of bytes 2..9.
  const Bytes head = {0x4C, 0x32, 0x31, 0x00, 0x03, 0xFF, 0xFC, 0xDE, 0xAD, 0xBE};
  ASSERT_EQ(f.size(), head.size() + 4);
  EXPECT_TRUE(std::equal(head.begin(), head.end(), f.begin()));
  const std::uint32_t crc = crc32(head.data() + 2, head.size() - 2);
  EXPECT_EQ(f[10], crc >> 24);
  EXPECT_EQ(f[11], (crc >> 16) & 0xFF);
  EXPECT_EQ(f[12], (crc >> 8) & 0xFF);
  EXPECT_EQ(f[13], crc & 0xFF);
}

TEST(Bytes, BigEndianByHand) {
  Bytes b;
  Writer w(b);
  w.u16(0x1234);
  w.u32(0xA1B2C3D4u);
  w.f64(1.0);    // 0x3FF0000000000000
  w.f64(-2.5);   // 0xC004000000000000
  w.i32(-2);
  const Bytes want = {0x12, 0x34, 0xA1, 0xB2, 0xC3, 0xD4, 0x3F, 0xF0, 0, 0, 0, 0, 0, 0,
                      0xC0, 0x04, 0, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFE};
  EXPECT_EQ(b, want);
  Reader r(b.data(), b.size());
  EXPECT_EQ(r.u16(), 0x1234);
  EXPECT_EQ(r.u32(), 0xA1B2C3D4u);
  EXPECT_EQ(r.f64(), 1.0);
  EXPECT_EQ(r.f64(), -2.5);
  EXPECT_EQ(r.i32(), -2);
  EXPECT_TRUE(r.done());
  r.u8();
  EXPECT_FALSE(r.ok());  // overrun
}

TEST(Frame, RoundTripByteByByte) {
  Bytes payload(1000);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 7);
  const Bytes f = encode_frame(0x20, payload);
  FrameDecoder d;
  Frame got;
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    d.push(&f[i], 1);
    EXPECT_FALSE(d.next(got));
  }
  d.push(&f.back(), 1);
  ASSERT_TRUE(d.next(got));
  EXPECT_EQ(got.type, 0x20);
  EXPECT_EQ(got.payload, payload);
  EXPECT_EQ(d.counts().frames, 1u);
  EXPECT_EQ(d.counts().skipped_bytes, 0u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(Frame, EmptyAndMaximalPayload) {
  FrameDecoder d;
  std::vector<Frame> fs;
  Bytes in = encode_frame(1, {});
  const Bytes big = encode_frame(2, Bytes(kMaxPayload, 0x4C));
  in.insert(in.end(), big.begin(), big.end());
  EXPECT_EQ(decode_all(d, in, &fs), (Bytes{1, 2}));
  EXPECT_EQ(fs[1].payload.size(), kMaxPayload);
  EXPECT_TRUE(encode_frame(3, Bytes(kMaxPayload + 1)).empty());
}

TEST(Frame, BadCrcDroppedAndCounted) {
  Bytes bad = encode_frame(5, {1, 2, 3, 4});
  bad[8] ^= 0x10;  // one payload bit
  const Bytes good = encode_frame(6, {9});
  Bytes in = bad;
  in.insert(in.end(), good.begin(), good.end());
  FrameDecoder d;
  EXPECT_EQ(decode_all(d, in, nullptr), Bytes{6});
  EXPECT_EQ(d.counts().bad_crc, 1u);
  EXPECT_EQ(d.counts().frames, 1u);
  EXPECT_EQ(d.counts().skipped_bytes, bad.size());
}

TEST(Frame, BadLengthDroppedAndCounted) {
  Bytes bad = {kSync0, kSync1, 0x30, 0xFF, 0xFF, 0x00, 0x00, 1, 2, 3};  // 65535 > kMaxPayload
  Bytes bad2 = encode_frame(8, {1, 2, 3});
  bad2[4] = 2;  // length no longer matches its complement
  bad.insert(bad.end(), bad2.begin(), bad2.end());
  const Bytes good = encode_frame(7, {1, 2});
  bad.insert(bad.end(), good.begin(), good.end());
  FrameDecoder d;
  EXPECT_EQ(decode_all(d, bad, nullptr), Bytes{7});
  EXPECT_EQ(d.counts().bad_length, 2u);
  EXPECT_EQ(d.counts().bad_crc, 0u);
}

TEST(Frame, ResynchronisesAfterGarbageAndText) {
  const std::string text = "leon2: fatal: something\nL2L";  // text with sync-like bytes
  Bytes in(text.begin(), text.end());
  const Bytes a = encode_frame(1, {0x4C, 0x32, 0x4C});
  in.insert(in.end(), a.begin(), a.end());
  in.push_back(0x4C);
  const Bytes b = encode_frame(2, {});
  in.insert(in.end(), b.begin(), b.end());
  FrameDecoder d;
  std::vector<Frame> fs;
  EXPECT_EQ(decode_all(d, in, &fs), (Bytes{1, 2}));
  EXPECT_EQ(fs[0].payload, (Bytes{0x4C, 0x32, 0x4C}));
  EXPECT_EQ(d.counts().skipped_bytes, text.size() + 1);
}

TEST(Frame, FrameInsideTruncatedFrameIsFound) {
  // A frame cut short (sender died mid-frame) followed by a whole one: the decoder rejects the
  // truncated frame's CRC once enough bytes are there and still finds the whole frame.
  Bytes in = encode_frame(1, Bytes(20, 0xAA));
  in.resize(10);
  const Bytes good = encode_frame(2, Bytes(30, 0x55));
  in.insert(in.end(), good.begin(), good.end());
  FrameDecoder d;
  EXPECT_EQ(decode_all(d, in, nullptr), Bytes{2});
  EXPECT_EQ(d.counts().bad_crc, 1u);
}

// Fuzz: random frames, random damage (bit flips, deleted and inserted bytes) in some of them,
// random chunking. Every undamaged frame must be delivered in order with its payload; a damaged
// one is never delivered altered (CRC-32 misses a random error with probability 2^-32).
TEST(Frame, FuzzDamagedStreams) {
  std::mt19937_64 rng(20261212);
  std::uint32_t damaged_total = 0, dropped_total = 0;
  for (int round = 0; round < 200; ++round) {
    Bytes stream;
    std::vector<Frame> sent;
    std::vector<bool> intact;
    const int n = 1 + static_cast<int>(rng() % 20);
    for (int i = 0; i < n; ++i) {
      Frame f;
      f.type = static_cast<std::uint8_t>(rng());
      f.payload.resize(rng() % 300);
      for (auto& b : f.payload) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0x4C : rng());
      Bytes bytes = encode_frame(f.type, f.payload);
      const bool damage = rng() % 4 == 0;
      if (damage) {
        const std::size_t at = 2 + rng() % (bytes.size() - 2);
        switch (rng() % 3) {
          case 0: bytes[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
          case 1: bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(at)); break;
          default: bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(rng()));
        }
        ++damaged_total;
      }
      if (rng() % 5 == 0) stream.push_back(static_cast<std::uint8_t>(rng()));  // noise between frames
      stream.insert(stream.end(), bytes.begin(), bytes.end());
      sent.push_back(f);
      intact.push_back(!damage);
    }
    // A trailing valid frame flushes any damaged frame whose length made the decoder wait.
    const Frame flush{0xEE, Bytes(kMaxPayload, 0)};
    const Bytes fl = encode_frame(flush.type, flush.payload);
    FrameDecoder d;
    std::vector<Frame> got;
    for (std::size_t pos = 0; pos < stream.size();) {
      const std::size_t k = std::min<std::size_t>(stream.size() - pos, 1 + rng() % 64);
      d.push(stream.data() + pos, k);
      Frame f;
      while (d.next(f)) got.push_back(f);
      pos += k;
    }
    for (int rep = 0; rep < 2; ++rep) {
      d.push(fl.data(), fl.size());
      Frame f;
      while (d.next(f)) got.push_back(f);
    }
    // Every intact frame appears, in order; nothing that was not sent appears.
    std::size_t gi = 0;
    for (std::size_t i = 0; i < sent.size(); ++i) {
      if (!intact[i]) continue;
      while (gi < got.size() && !(got[gi].type == sent[i].type && got[gi].payload == sent[i].payload)) ++gi;
      ASSERT_LT(gi, got.size()) << "round " << round << ": intact frame " << i << " lost";
      ++gi;
    }
    for (const Frame& g : got) {
      bool known = g.type == flush.type && g.payload == flush.payload;
      for (const Frame& s : sent) known = known || (g.type == s.type && g.payload == s.payload);
      ASSERT_TRUE(known) << "round " << round << ": delivered a frame that was never sent";
    }
    dropped_total += d.counts().bad_crc + d.counts().bad_length;
  }
  EXPECT_GT(damaged_total, 100u);
  EXPECT_GE(dropped_total, damaged_total / 2);  // damage is detected, not silently skipped
}
