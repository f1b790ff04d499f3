// Truncated and corrupted files: every case must end in a clean gnc::mcap::Error naming the file
// (never a crash, another exception type or a huge allocation). Run once under AddressSanitizer.
#include <gtest/gtest.h>

#include <random>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/reader.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::TempDir;

enum class Outcome { Ok, CleanError };

// Opens, streams every message and verifies; returns how it ended. Any exception other than
// gnc::mcap::Error propagates and fails the test.
Outcome read_fully(const std::string& path, std::string* message = nullptr) {
  try {
    Reader r(path);
    MessageStream s = r.messages();
    Message m;
    while (s.next(m)) {
    }
    r.verify();
    return Outcome::Ok;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    if (message) *message = what;
    return Outcome::CleanError;
  }
}

std::vector<uint8_t> sample_file(const TempDir& dir, Compression c) {
  Writer w;
  WriterOptions opt;
  opt.compression = c;
  opt.chunk.bytes = 2048;
  w.open(dir.file("good.mcap"), opt);
  test::write_sample(w, 3, 200, 11);
  w.close();
  return test::read_bytes(dir.file("good.mcap"));
}

class Corruption : public ::testing::TestWithParam<Compression> {};

TEST_P(Corruption, EveryTruncationIsACleanError) {
  TempDir dir;
  const std::vector<uint8_t> good = sample_file(dir, GetParam());
  ASSERT_EQ(read_fully(dir.file("good.mcap")), Outcome::Ok);
  const std::string bad = dir.file("cut.mcap");
  std::vector<size_t> lengths;
  for (size_t n = 0; n < good.size(); n += 1 + good.size() / 200) lengths.push_back(n);
  for (size_t k = 1; k <= 64; ++k) lengths.push_back(good.size() - k);
  for (size_t n : lengths) {
    test::write_bytes(bad, std::vector<uint8_t>(good.begin(), good.begin() + n));
    std::string msg;
    EXPECT_EQ(read_fully(bad, &msg), Outcome::CleanError) << "length " << n;
  }
  // A file cut in its data section names the way out.
  test::write_bytes(bad, std::vector<uint8_t>(good.begin(), good.begin() + good.size() / 2));
  std::string msg;
  read_fully(bad, &msg);
  EXPECT_NE(msg.find("gnc bag recover"), std::string::npos) << msg;
}

// Every byte of the file is covered by a check (magic, data section CRC, chunk CRC, summary
// CRC, footer), so each single-byte flip must be detected.
TEST_P(Corruption, EveryByteFlipIsDetected) {
  TempDir dir;
  const std::vector<uint8_t> good = sample_file(dir, GetParam());
  const std::string bad = dir.file("flip.mcap");
  std::mt19937_64 rng(1234);
  for (int i = 0; i < 400; ++i) {
    std::vector<uint8_t> b = good;
    const size_t at = static_cast<size_t>(rng() % b.size());
    const uint8_t mask = static_cast<uint8_t>(1u + rng() % 255u);
    b[at] ^= mask;
    test::write_bytes(bad, b);
    EXPECT_EQ(read_fully(bad), Outcome::CleanError) << "offset " << at << " mask " << int(mask);
  }
}

// Several flips at once, also into length fields: clean errors only.
TEST_P(Corruption, MultipleFlipsNeverCrash) {
  TempDir dir;
  const std::vector<uint8_t> good = sample_file(dir, GetParam());
  const std::string bad = dir.file("flips.mcap");
  std::mt19937_64 rng(99);
  for (int i = 0; i < 200; ++i) {
    std::vector<uint8_t> b = good;
    for (int k = 0; k < 8; ++k) b[rng() % b.size()] = static_cast<uint8_t>(rng());
    test::write_bytes(bad, b);
    read_fully(bad);  // Ok or CleanError; anything else fails the test
  }
}

INSTANTIATE_TEST_SUITE_P(Compressions, Corruption,
                         ::testing::Values(Compression::None, Compression::Lz4,
                                           Compression::Zstd),
                         [](const auto& info) {
                           const char* n = compression_name(info.param);
                           return std::string(*n ? n : "none");
                         });

TEST(Corruption, ChunkCrcMismatchIsNamed) {
  TempDir dir;
  std::vector<uint8_t> b = sample_file(dir, Compression::None);
  Reader good(dir.file("good.mcap"));
  const ChunkIndex ci = good.chunk_indexes().at(1);
  b[ci.chunk_start_offset + ci.chunk_length - 5] ^= 0x40;  // inside a message's payload
  test::write_bytes(dir.file("bad.mcap"), b);
  Reader r(dir.file("bad.mcap"));  // the summary is intact
  MessageStream s = r.messages();
  Message m;
  try {
    while (s.next(m)) {
    }
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("chunk CRC mismatch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("offset " + std::to_string(ci.chunk_start_offset)),
              std::string::npos)
        << e.what();
  }
}

TEST(Corruption, NotAnMcapFile) {
  TempDir dir;
  test::write_bytes(dir.file("x.mcap"), std::vector<uint8_t>(100, 'x'));
  std::string msg;
  EXPECT_EQ(read_fully(dir.file("x.mcap"), &msg), Outcome::CleanError);
  EXPECT_NE(msg.find("not an MCAP file"), std::string::npos) << msg;
  EXPECT_THROW(Reader(dir.file("missing.mcap")), Error);
  EXPECT_THROW(Reader(dir.path()), Error);  // a folder
}

}  // namespace
}  // namespace gnc::mcap
