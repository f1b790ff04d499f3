// Metadata records: written by Writer::add_metadata between chunks, read back by read_metadata,
// counted in the statistics, listed in the summary (opcode 0x0D), and the file still verifies.
#include <gtest/gtest.h>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::TempDir;

std::string write_with_metadata(const TempDir& dir) {
  Writer w;
  WriterOptions opt;
  opt.chunk.bytes = 2048;
  w.open(dir.file("m.mcap"), opt);
  w.add_metadata("gnc.scenario", {{"yaml", "name: a\nseed: 1\n"}, {"source", "x.yaml"}});
  test::write_sample(w, 2, 200, 5);
  w.add_metadata("second", {});
  w.close();
  return dir.file("m.mcap");
}

TEST(Metadata, RoundTripInFileOrder) {
  TempDir dir;
  const std::string path = write_with_metadata(dir);
  const std::vector<Metadata> m = read_metadata(path);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "gnc.scenario");
  EXPECT_EQ(m[0].metadata.at("yaml"), "name: a\nseed: 1\n");
  EXPECT_EQ(m[0].metadata.at("source"), "x.yaml");
  EXPECT_EQ(m[1].name, "second");
  EXPECT_TRUE(m[1].metadata.empty());
  Reader r(path);
  EXPECT_EQ(r.statistics().metadata_count, 2u);
  EXPECT_EQ(r.verify().messages, 200u);
}

TEST(Metadata, FileWithoutMetadataGivesNone) {
  TempDir dir;
  Writer w;
  w.open(dir.file("n.mcap"));
  test::write_sample(w, 1, 10);
  w.close();
  EXPECT_TRUE(read_metadata(dir.file("n.mcap")).empty());
}

TEST(Metadata, TruncatedFileIsAnError) {
  TempDir dir;
  const std::string path = write_with_metadata(dir);
  std::vector<uint8_t> b = test::read_bytes(path);
  b.resize(60);  // inside the first metadata record
  test::write_bytes(dir.file("t.mcap"), b);
  try {
    read_metadata(dir.file("t.mcap"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.mcap: offset"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnc::mcap
