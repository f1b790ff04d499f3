// Recovery of unfinished files: after an unclosed writer, after a real SIGKILL, with a damaged
// chunk in the middle.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <random>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::TempDir;

uint64_t count_messages(const std::string& path) {
  Reader r(path);
  const VerifyReport v = r.verify();
  uint64_t n = 0;
  MessageStream s = r.messages();
  Message m;
  while (s.next(m)) ++n;
  EXPECT_EQ(n, v.messages);
  EXPECT_EQ(n, r.statistics().message_count);
  return n;
}

TEST(Recover, DefaultOutputNames) {
  EXPECT_EQ(default_recover_output("a/run.mcap.tmp"), "a/run.mcap");
  EXPECT_EQ(default_recover_output("run.mcap"), "run.recovered.mcap");
  EXPECT_EQ(default_recover_output("run.bin"), "run.bin.recovered.mcap");
}

class RecoverUnclosed : public ::testing::TestWithParam<Compression> {};

TEST_P(RecoverUnclosed, KeepsCompleteChunksOfATruncatedTmp) {
  TempDir dir;
  const std::string tmp = dir.file("run.mcap.tmp");
  uint64_t after5 = 0;
  uint64_t after6 = 0;
  {
    Writer w;
    WriterOptions opt;
    opt.compression = GetParam();
    opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
    w.open(dir.file("run.mcap"), opt);
    const uint16_t s = w.add_schema("T", "omgidl", std::string("struct T { long x; };"));
    const uint16_t a = w.add_channel("/a", "cdr", s);
    const uint16_t b = w.add_channel("/b", "cdr", s);
    std::vector<uint8_t> d(64, 3);
    std::mt19937_64 rng(3);
    for (uint32_t i = 0; i < 600; ++i) {
      for (auto& x : d) x = static_cast<uint8_t>(rng());  // incompressible: chunks dominate
      w.write(i % 2 ? a : b, i / 2 + 1, 1000u * i, 1000u * i, d.data(), d.size());
      if (i % 100 == 99) w.flush_chunk();
      if (i == 499) after5 = w.bytes_written();
    }
    after6 = w.bytes_written();
  }  // destroyed without close(): like a killed process, the .tmp stays
  ASSERT_TRUE(std::filesystem::exists(tmp));
  EXPECT_FALSE(std::filesystem::exists(dir.file("run.mcap")));
  try {
    Reader r(tmp);
    FAIL() << "an unfinished file must not open";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gnc bag recover"), std::string::npos) << e.what();
  }
  // Cut the sixth chunk in half, as a kill during its write would.
  std::vector<uint8_t> bytes = test::read_bytes(tmp);
  ASSERT_EQ(bytes.size(), after6);
  bytes.resize((after5 + after6) / 2);
  test::write_bytes(tmp, bytes);

  const RecoverResult res = recover(tmp, default_recover_output(tmp));
  EXPECT_EQ(res.output, dir.file("run.mcap"));
  EXPECT_EQ(res.messages, 500u);
  EXPECT_EQ(res.chunks_kept, 5u);
  EXPECT_EQ(res.chunks_dropped, 0u);
  EXPECT_FALSE(res.stop_reason.empty());
  EXPECT_EQ(count_messages(res.output), 500u);
  Reader r(res.output);
  ASSERT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.channels().at(1).topic, "/a");  // channel ids kept
  EXPECT_EQ(r.schemas().at(1).name, "T");
  EXPECT_EQ(r.chunk_indexes().at(0).compression, compression_name(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Compressions, RecoverUnclosed,
                         ::testing::Values(Compression::None, Compression::Lz4,
                                           Compression::Zstd),
                         [](const auto& info) {
                           const char* n = compression_name(info.param);
                           return std::string(*n ? n : "none");
                         });

TEST(Recover, AfterRealSigkill) {
  TempDir dir;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    Writer w;
    WriterOptions opt;
    opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
    w.open(dir.file("killed.mcap"), opt);
    test::write_sample(w, 4, 300, 5);
    w.flush_chunk();
    test::write_sample(w, 4, 50, 6);  // in the open chunk: lost
    raise(SIGKILL);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  const RecoverResult res = recover(dir.file("killed.mcap.tmp"), dir.file("killed.mcap"));
  EXPECT_EQ(res.messages, 300u);
  EXPECT_EQ(count_messages(dir.file("killed.mcap")), 300u);
  EXPECT_EQ(Reader(dir.file("killed.mcap")).channels().size(), 8u);  // 4 + 4 channels kept
}

TEST(Recover, DropsADamagedChunkAndKeepsTheRest) {
  TempDir dir;
  Writer w;
  WriterOptions opt;
  opt.compression = Compression::Zstd;
  opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
  w.open(dir.file("a.mcap"), opt);
  for (uint64_t k = 0; k < 4; ++k) {  // four chunks of 100 messages
    test::write_sample(w, 3, 100, k);
    w.flush_chunk();
  }
  w.close();
  Reader good(dir.file("a.mcap"));
  ASSERT_EQ(good.chunk_indexes().size(), 4u);
  const ChunkIndex ci = good.chunk_indexes().at(2);
  std::vector<uint8_t> b = test::read_bytes(dir.file("a.mcap"));
  b[ci.chunk_start_offset + ci.chunk_length - 10] ^= 0xFF;
  test::write_bytes(dir.file("bad.mcap"), b);
  const RecoverResult res = recover(dir.file("bad.mcap"), dir.file("fixed.mcap"));
  EXPECT_EQ(res.chunks_dropped, 1u);
  EXPECT_EQ(res.chunks_kept, 3u);
  EXPECT_EQ(res.messages, 300u);
  EXPECT_TRUE(res.stop_reason.empty()) << res.stop_reason;
  EXPECT_EQ(count_messages(dir.file("fixed.mcap")), 300u);
}

TEST(Recover, RefusesNonMcapAndSelfOverwrite) {
  TempDir dir;
  test::write_bytes(dir.file("x.mcap"), std::vector<uint8_t>(64, 0));
  EXPECT_THROW(recover(dir.file("x.mcap"), dir.file("y.mcap")), Error);
  EXPECT_THROW(recover(dir.file("x.mcap"), dir.file("x.mcap")), Error);
  EXPECT_THROW(recover(dir.file("missing.mcap"), dir.file("y.mcap")), Error);
}

}  // namespace
}  // namespace gnc::mcap
