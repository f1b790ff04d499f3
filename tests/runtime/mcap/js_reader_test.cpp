// Files written by gnc_mcap, read by the independent reader @mcap/core (js/read_mcap.mjs).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>

#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"
#include "gnc/mcap/writer.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::TempDir;

struct NodeResult {
  int exit_code = -1;
  std::string output;
};

NodeResult read_with_node(const std::string& file) {
  const std::string cmd =
      "node '" GNC_MCAP_JS_DIR "/read_mcap.mjs' '" + file + "' 2>&1";
  NodeResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

nlohmann::json read_json(const std::string& file) {
  const NodeResult r = read_with_node(file);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? nlohmann::json::parse(r.output) : nlohmann::json::object();
}

std::map<std::string, int> counts_by_topic(const test::Sample& s) {
  std::map<std::string, int> c;
  for (const Message& m : s.messages) ++c[s.topics[m.channel_id - 1]];
  return c;
}

class JsReader : public ::testing::TestWithParam<Compression> {};

TEST_P(JsReader, ReadsEverythingTheWriterWrote) {
  TempDir dir;
  const std::string path = dir.file("run.mcap");
  Writer w;
  WriterOptions opt;
  opt.compression = GetParam();
  opt.chunk.bytes = 16 * 1024;
  opt.profile = "";
  w.open(path, opt);
  const test::Sample s = test::write_sample(w, 5, 3000, 3);
  w.close();

  const nlohmann::json j = read_json(path);
  ASSERT_TRUE(j.contains("indexed")) << j.dump();
  const auto& ix = j["indexed"];
  EXPECT_EQ(ix["library"], "gnc-mcap 0.2");
  EXPECT_EQ(ix["messages"], 3000);
  EXPECT_EQ(j["stream"]["messages"], 3000);
  EXPECT_TRUE(ix["ordered"].get<bool>());
  EXPECT_TRUE(j["dataSectionCrcValid"].get<bool>());
  EXPECT_EQ(ix["statistics"]["messageCount"], 3000);
  EXPECT_EQ(ix["statistics"]["channelCount"], 5);
  EXPECT_EQ(ix["chunks"], Reader(path).chunk_indexes().size());
  EXPECT_EQ(ix["compressions"], nlohmann::json::array({compression_name(GetParam())}));
  EXPECT_EQ(ix["summaryOffsets"], nlohmann::json::array({3, 4, 8, 11}));
  for (const auto& [topic, n] : counts_by_topic(s)) {
    EXPECT_EQ(ix["counts"][topic], n) << topic;
    EXPECT_EQ(j["stream"]["counts"][topic], n) << topic;
    const auto& seq = ix["sequences"][topic];
    for (int k = 0; k < n; ++k) EXPECT_EQ(seq[k], k + 1) << topic;
    const auto& ch = ix["channels"][topic];
    EXPECT_EQ(ch["messageEncoding"], "cdr");
    EXPECT_EQ(ch["schemaName"], "gnc::msg::Tick");
    EXPECT_EQ(ch["schemaEncoding"], "omgidl");
    EXPECT_EQ(ch["metadata"]["qos"], "reliability: reliable\ndurability: volatile\n");
  }
}

INSTANTIATE_TEST_SUITE_P(Compressions, JsReader,
                         ::testing::Values(Compression::None, Compression::Lz4,
                                           Compression::Zstd),
                         [](const auto& info) {
                           const char* n = compression_name(info.param);
                           return std::string(*n ? n : "none");
                         });

// Default 1 MiB chunks: lz4 frames of several linked 64 KiB blocks, large zstd frames.
TEST_P(JsReader, ReadsLargeChunks) {
  TempDir dir;
  const std::string path = dir.file("big.mcap");
  Writer w;
  WriterOptions opt;
  opt.compression = GetParam();
  w.open(path, opt);
  const test::Sample s = test::write_sample(w, 4, 12000, 21);
  w.close();
  const nlohmann::json j = read_json(path);
  EXPECT_EQ(j["indexed"]["messages"], 12000);
  EXPECT_EQ(j["stream"]["messages"], 12000);
  EXPECT_GE(j["indexed"]["chunks"].get<int>(), 1);
  for (const auto& [topic, n] : counts_by_topic(s)) EXPECT_EQ(j["indexed"]["counts"][topic], n);
}

// Metadata records (the recorder's scenario) through both @mcap/core readers.
TEST(JsReaderMetadata, ReadsMetadataRecords) {
  TempDir dir;
  const std::string path = dir.file("meta.mcap");
  Writer w;
  w.open(path);
  w.add_metadata("gnc.scenario", {{"yaml", "name: x\n"}});
  test::write_sample(w, 2, 50, 8);
  w.close();
  const nlohmann::json j = read_json(path);
  const nlohmann::json expected =
      nlohmann::json::array({{{"name", "gnc.scenario"}, {"metadata", {{"yaml", "name: x\n"}}}}});
  EXPECT_EQ(j["indexed"]["metadata"], expected) << j.dump();
  EXPECT_EQ(j["stream"]["metadata"], expected) << j.dump();
  EXPECT_EQ(j["indexed"]["statistics"]["metadataCount"], 1);
  EXPECT_EQ(j["indexed"]["messages"], 50);
}

std::string write_small(const TempDir& dir, Compression c) {
  Writer w;
  WriterOptions opt;
  opt.compression = c;
  opt.chunk.bytes = 4096;
  w.open(dir.file("a.mcap"), opt);
  test::write_sample(w, 2, 300, 4);
  w.close();
  return dir.file("a.mcap");
}

TEST(JsReaderCrc, FlippedChunkByteIsDetected) {
  TempDir dir;
  const std::string path = write_small(dir, Compression::None);
  const ChunkIndex ci = Reader(path).chunk_indexes().at(1);
  std::vector<uint8_t> b = test::read_bytes(path);
  b[ci.chunk_start_offset + ci.chunk_length - 7] ^= 0x10;
  test::write_bytes(dir.file("bad.mcap"), b);
  const NodeResult r = read_with_node(dir.file("bad.mcap"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Incorrect chunk CRC"), std::string::npos) << r.output;
}

TEST(JsReaderCrc, FlippedCompressedByteIsDetected) {
  for (Compression c : {Compression::Lz4, Compression::Zstd}) {
    TempDir dir;
    const std::string path = write_small(dir, c);
    const ChunkIndex ci = Reader(path).chunk_indexes().at(0);
    std::vector<uint8_t> b = test::read_bytes(path);
    b[ci.chunk_start_offset + ci.chunk_length / 2] ^= 0x5A;
    test::write_bytes(dir.file("bad.mcap"), b);
    const NodeResult r = read_with_node(dir.file("bad.mcap"));
    EXPECT_EQ(r.exit_code, 1) << compression_name(c) << ": " << r.output;
  }
}

TEST(JsReaderCrc, FlippedSummaryByteIsDetected) {
  TempDir dir;
  const std::string path = write_small(dir, Compression::Zstd);
  std::vector<uint8_t> b = test::read_bytes(path);
  b[b.size() - 8 - 29 - 30] ^= 0x01;  // in the summary offset section
  test::write_bytes(dir.file("bad.mcap"), b);
  const NodeResult r = read_with_node(dir.file("bad.mcap"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Incorrect summary CRC"), std::string::npos) << r.output;
}

TEST(JsReaderRecover, RecoveredFileReads) {
  TempDir dir;
  {
    Writer w;
    WriterOptions opt;
    opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
    w.open(dir.file("k.mcap"), opt);
    test::write_sample(w, 3, 250, 8);
    w.flush_chunk();
    test::write_sample(w, 3, 20, 9);  // lost with the open chunk
  }  // not closed
  const NodeResult unfinished = read_with_node(dir.file("k.mcap.tmp"));
  EXPECT_EQ(unfinished.exit_code, 1) << unfinished.output;
  const RecoverResult res = recover(dir.file("k.mcap.tmp"), dir.file("k.mcap"));
  EXPECT_EQ(res.messages, 250u);
  const nlohmann::json j = read_json(dir.file("k.mcap"));
  EXPECT_EQ(j["indexed"]["messages"], 250);
  EXPECT_EQ(j["stream"]["messages"], 250);
}

// The other direction: files from @mcap/core's writer (js/write_mcap.mjs), read by gnc_mcap.
class JsWriter : public ::testing::TestWithParam<const char*> {};

TEST_P(JsWriter, CppReaderReadsIt) {
  TempDir dir;
  const std::string path = dir.file("js.mcap");
  const std::string cmd = "node '" GNC_MCAP_JS_DIR "/write_mcap.mjs' '" + path + "' " +
                          GetParam() + " 3 1500 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  Reader r(path);
  EXPECT_TRUE(r.indexed());
  EXPECT_EQ(r.header().library, "mcap-js");
  EXPECT_EQ(r.header().profile, "js-profile");
  ASSERT_EQ(r.channels().size(), 3u);
  EXPECT_EQ(r.channels().at(0).topic, "/js0");
  EXPECT_EQ(r.channels().at(2).metadata.at("k"), "v2");
  EXPECT_EQ(r.schemas().at(r.channels().at(0).schema_id).name, "js::Sample");
  EXPECT_EQ(r.statistics().message_count, 1500u);
  for (const ChunkIndex& ci : r.chunk_indexes())
    EXPECT_EQ(ci.compression, std::string(GetParam()) == "lz4" ? "lz4" : "");
  MessageStream s = r.messages();
  Message m;
  uint32_t i = 0;
  for (; s.next(m); ++i) {
    ASSERT_EQ(m.sequence, i);
    EXPECT_EQ(m.channel_id, r.channels().at(i % 3).id);
    EXPECT_EQ(m.log_time, 1000000000u + 1000u * i);
    EXPECT_EQ(m.publish_time, m.log_time - 7);
    ASSERT_EQ(m.data.size(), 16u + i % 50);
    for (size_t k = 0; k < m.data.size(); ++k) ASSERT_EQ(m.data[k], (i + k) % 251);
  }
  EXPECT_EQ(i, 1500u);
  EXPECT_EQ(r.verify().messages, 1500u);
}

INSTANTIATE_TEST_SUITE_P(Compressions, JsWriter, ::testing::Values("none", "lz4"));

}  // namespace
}  // namespace gnc::mcap
