// Write -> read for each compression: message bytes, times, sequences, order and summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/writer.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::read_all;
using test::TempDir;

// The order a reader must produce: by log time, ties in write order.
std::vector<Message> by_log_time(std::vector<Message> v) {
  std::stable_sort(v.begin(), v.end(),
                   [](const Message& a, const Message& b) { return a.log_time < b.log_time; });
  return v;
}

void expect_same(const std::vector<Message>& a, const std::vector<Message>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].channel_id, b[i].channel_id) << i;
    EXPECT_EQ(a[i].sequence, b[i].sequence) << i;
    EXPECT_EQ(a[i].log_time, b[i].log_time) << i;
    EXPECT_EQ(a[i].publish_time, b[i].publish_time) << i;
    EXPECT_EQ(a[i].data, b[i].data) << i;
  }
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, MessagesSummaryAndOrder) {
  TempDir dir;
  const std::string path = dir.file("run.mcap");
  Writer w;
  WriterOptions opt;
  opt.compression = GetParam();
  opt.chunk.bytes = 8 * 1024;  // many chunks
  w.open(path, opt);
  EXPECT_TRUE(std::filesystem::exists(path + ".tmp"));
  EXPECT_FALSE(std::filesystem::exists(path));
  const test::Sample s = test::write_sample(w, 5, 2000);
  w.close();
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  Reader r(path);
  EXPECT_TRUE(r.indexed());
  EXPECT_EQ(r.header().library, "gnc-mcap 0.2");
  ASSERT_EQ(r.schemas().size(), 1u);
  EXPECT_EQ(r.schemas().at(1).encoding, "omgidl");
  EXPECT_EQ(std::string(r.schemas().at(1).data.begin(), r.schemas().at(1).data.end()),
            test::kIdl);
  ASSERT_EQ(r.channels().size(), 5u);
  for (const auto& [id, ch] : r.channels()) {
    EXPECT_EQ(ch.topic, s.topics[id - 1]);
    EXPECT_EQ(ch.message_encoding, "cdr");
    EXPECT_EQ(ch.schema_id, 1);
    EXPECT_EQ(ch.metadata.at("qos"), "reliability: reliable\ndurability: volatile\n");
  }
  const Statistics& st = r.statistics();
  EXPECT_EQ(st.message_count, 2000u);
  EXPECT_GT(st.chunk_count, 10u);
  EXPECT_EQ(r.chunk_indexes().size(), st.chunk_count);
  uint64_t sum = 0;
  for (const auto& [ch, n] : st.channel_message_counts) sum += n;
  EXPECT_EQ(sum, 2000u);
  for (const ChunkIndex& ci : r.chunk_indexes())
    EXPECT_EQ(ci.compression, compression_name(GetParam()));

  expect_same(read_all(r), by_log_time(s.messages));
  const VerifyReport v = r.verify();
  EXPECT_EQ(v.messages, 2000u);
  EXPECT_EQ(v.chunks, st.chunk_count);
  EXPECT_TRUE(v.data_crc_checked);
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip,
                         ::testing::Values(Compression::None, Compression::Lz4,
                                           Compression::Zstd),
                         [](const auto& info) {
                           const char* n = compression_name(info.param);
                           return std::string(*n ? n : "none");
                         });

TEST(RoundTrip, EmptyFileAndUnusedChannel) {
  TempDir dir;
  Writer w;
  w.open(dir.file("empty.mcap"));
  w.add_channel("/silent", "cdr", 0);
  w.close();
  Reader r(dir.file("empty.mcap"));
  EXPECT_EQ(r.statistics().message_count, 0u);
  EXPECT_EQ(r.channels().size(), 1u);
  EXPECT_TRUE(read_all(r).empty());
  EXPECT_EQ(r.verify().messages, 0u);
}

TEST(RoundTrip, FileLayoutMagicAndFooter) {
  TempDir dir;
  Writer w;
  w.open(dir.file("a.mcap"));
  test::write_sample(w, 2, 50);
  w.close();
  const std::vector<uint8_t> b = test::read_bytes(dir.file("a.mcap"));
  ASSERT_GT(b.size(), 16u + 29u);
  EXPECT_TRUE(std::equal(kMagic, kMagic + 8, b.begin()));
  EXPECT_TRUE(std::equal(kMagic, kMagic + 8, b.end() - 8));
  const size_t footer = b.size() - 8 - 29;
  EXPECT_EQ(b[footer], 0x02);
  uint64_t summary_start = 0;
  for (int i = 0; i < 8; ++i) summary_start |= uint64_t(b[footer + 9 + i]) << (8 * i);
  EXPECT_EQ(b[summary_start - 13], 0x0F);  // data end record precedes the summary
  EXPECT_EQ(b[summary_start], 0x03);       // summary begins with the schemas
}

// The reader's linear-scan path: the same data section with a footer that has no summary.
TEST(RoundTrip, UnindexedFileIsScanned) {
  TempDir dir;
  Writer w;
  WriterOptions opt;
  opt.chunk.bytes = 4096;
  w.open(dir.file("a.mcap"), opt);
  const test::Sample s = test::write_sample(w, 3, 500);
  w.close();
  std::vector<uint8_t> b = test::read_bytes(dir.file("a.mcap"));
  uint64_t summary_start = 0;
  for (int i = 0; i < 8; ++i) summary_start |= uint64_t(b[b.size() - 37 + 9 + i]) << (8 * i);
  b.resize(summary_start);  // keep the data end record
  const uint8_t footer[29] = {0x02, 20};  // summary_start 0, summary_offset_start 0, CRC 0
  b.insert(b.end(), footer, footer + 29);
  b.insert(b.end(), kMagic, kMagic + 8);
  test::write_bytes(dir.file("b.mcap"), b);
  Reader r(dir.file("b.mcap"));
  EXPECT_FALSE(r.indexed());
  EXPECT_EQ(r.statistics().message_count, 500u);
  EXPECT_EQ(r.channels().size(), 3u);
  expect_same(read_all(r), by_log_time(s.messages));
  EXPECT_EQ(r.verify().messages, 500u);
}

TEST(Writer, SchemaDeduplicationAndBadIds) {
  TempDir dir;
  Writer w;
  w.open(dir.file("a.mcap"));
  EXPECT_EQ(w.add_schema("A", "omgidl", std::string("struct A {};")), 1);
  EXPECT_EQ(w.add_schema("B", "omgidl", std::string("struct B {};")), 2);
  EXPECT_EQ(w.add_schema("A", "omgidl", std::string("struct A {};")), 1);
  EXPECT_THROW(w.add_channel("/x", "cdr", 9), std::invalid_argument);
}

TEST(Writer, UnknownChannelIsRejected) {
  TempDir dir;
  Writer w;
  w.open(dir.file("a.mcap"));
  const uint8_t d[4] = {};
  EXPECT_THROW(w.write(3, 1, 0, 0, d, 4), std::invalid_argument);
  w.close();  // still usable
}

}  // namespace
}  // namespace gnc::mcap

namespace gnc::mcap {
namespace {

// Chunks that overlap in time, a later chunk starting earlier, equal log times across chunks,
// and messages out of order inside a chunk: log-time order, ties in file order.
TEST(RoundTrip, OverlappingChunksMergeByLogTimeThenFileOrder) {
  test::TempDir dir;
  Writer w;
  WriterOptions opt;
  opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
  w.open(dir.file("a.mcap"), opt);
  const uint16_t c = w.add_channel("/x", "cdr", 0);
  const uint8_t d[1] = {0};
  auto put = [&](uint32_t seq, uint64_t t) { w.write(c, seq, t, t, d, 1); };
  put(1, 10);
  put(2, 20);
  w.flush_chunk();
  put(3, 5);
  put(4, 20);
  put(5, 20);
  w.flush_chunk();
  put(6, 30);
  put(7, 25);
  w.close();
  Reader r(dir.file("a.mcap"));
  std::vector<uint32_t> seqs;
  MessageStream s = r.messages();
  Message m;
  while (s.next(m)) seqs.push_back(m.sequence);
  EXPECT_EQ(seqs, (std::vector<uint32_t>{3, 1, 2, 4, 5, 7, 6}));
  EXPECT_EQ(r.chunk_indexes().at(1).message_start_time, 5u);
  EXPECT_EQ(r.chunk_indexes().at(2).message_end_time, 30u);
}

}  // namespace
}  // namespace gnc::mcap
