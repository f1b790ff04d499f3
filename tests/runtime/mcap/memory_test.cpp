// A file's bytes held in memory read, verify, give their metadata and recover exactly as the file
// does; errors name the name given for the bytes.
#include <gtest/gtest.h>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::TempDir;

TEST(InMemory, ReadsAsTheFile) {
  TempDir dir;
  const std::string path = dir.file("m.mcap");
  {
    Writer w;
    WriterOptions opt;
    opt.chunk.bytes = 2048;
    w.open(path, opt);
    w.add_metadata("gnc.scenario", {{"yaml", "name: a\n"}});
    test::write_sample(w, 3, 300, 7);
    w.close();
  }
  const std::vector<uint8_t> bytes = test::read_bytes(path);
  const Reader file(path);
  const Reader memory("in-memory.mcap", bytes);
  EXPECT_EQ(memory.path(), "in-memory.mcap");
  EXPECT_EQ(memory.file_size(), bytes.size());
  EXPECT_EQ(memory.verify().messages, 300u);
  EXPECT_EQ(memory.chunk_indexes().size(), file.chunk_indexes().size());
  EXPECT_EQ(memory.channels().size(), 3u);
  const std::vector<Message> a = test::read_all(file), b = test::read_all(memory);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].log_time, b[i].log_time);
    EXPECT_EQ(a[i].data, b[i].data);
  }
  const std::vector<Metadata> md = read_metadata("in-memory.mcap", bytes);
  ASSERT_EQ(md.size(), 1u);
  EXPECT_EQ(md[0].metadata.at("yaml"), "name: a\n");
}

TEST(InMemory, ErrorsNameTheGivenName) {
  std::vector<uint8_t> bytes(kMagic, kMagic + sizeof kMagic);
  bytes.push_back(0x01);  // a header record whose length is cut off
  try {
    Reader r("shown-name.mcap", bytes);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("shown-name.mcap: offset 8:", 0), 0u) << e.what();
  }
}

TEST(InMemory, RecoverKeepsTheCompleteChunks) {
  TempDir dir;
  const std::string path = dir.file("u.mcap");
  uint64_t after_chunks = 0;
  {
    Writer w;
    WriterOptions opt;
    opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
    w.open(path, opt);
    test::write_sample(w, 2, 100, 3);
    w.flush_chunk();
    after_chunks = w.bytes_written();
    test::write_sample(w, 2, 10, 4);
  }  // never closed: the .tmp holds one complete chunk
  std::vector<uint8_t> bytes = test::read_bytes(path + ".tmp");
  ASSERT_GE(bytes.size(), after_chunks);
  const RecoverResult res = recover("unfinished.mcap", bytes, dir.file("r.mcap"));
  EXPECT_EQ(res.messages, 100u);
  EXPECT_EQ(res.chunks_kept, 1u);
  EXPECT_EQ(Reader(dir.file("r.mcap")).verify().messages, 100u);
  EXPECT_THROW(recover("not-mcap", std::vector<uint8_t>(40, 0), dir.file("x.mcap")), Error);
}

}  // namespace
}  // namespace gnc::mcap
