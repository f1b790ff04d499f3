// What recovery checks: schema, channel and metadata records by their check records (and
// schemas and channels by their copies in chunks), chunks by their CRC; a record that fails is
// dropped or replaced and named; broken framing is skipped to the next record that checks out;
// and, over random damage, nothing recovery keeps as checked differs from what was written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <set>
#include <thread>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

using test::TempDir;

const char* kTopics[] = {"gnc/alpha", "gnc/bravo", "gnc/charlie"};
const char* kYaml = "name: nominal_entry\nseed: 7\n";

// What recovery may keep of a recording, as comparable values.
struct Content {
  std::set<std::tuple<std::string, uint32_t, uint64_t, std::vector<uint8_t>>> messages;  // topic, seq, time, data
  std::set<std::pair<std::string, std::string>> schemas;                                  // name, data
  std::set<std::tuple<std::string, std::string, std::map<std::string, std::string>>> channels;
  std::set<std::pair<std::string, std::map<std::string, std::string>>> metadata;
};

Content content_of(const std::string& path) {
  Content c;
  Reader r(path);
  r.verify();
  for (const auto& [id, s] : r.schemas()) c.schemas.insert({s.name, std::string(s.data.begin(), s.data.end())});
  for (const auto& [id, ch] : r.channels()) {
    auto s = r.schemas().find(ch.schema_id);
    c.channels.insert({ch.topic, s == r.schemas().end() ? "" : s->second.name, ch.metadata});
  }
  MessageStream st = r.messages();
  Message m;
  while (st.next(m)) c.messages.insert({r.channels().at(m.channel_id).topic, m.sequence, m.log_time, m.data});
  for (const Metadata& md : read_metadata(path)) c.metadata.insert({md.name, md.metadata});
  return c;
}

struct Unfinished {
  std::string path;
  std::vector<uint64_t> chunk_ends;  // file offset after each chunk and its message indexes
};

// An unfinished recording, as a killed recorder leaves it: a schema, three channels, the
// scenario metadata, three chunks of 100 messages, then a silent fourth channel and a second
// metadata record written after the last chunk.
Unfinished unfinished(const TempDir& dir, Compression c = Compression::Zstd) {
  Unfinished u;
  Writer w;
  WriterOptions opt;
  opt.compression = c;
  opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
  w.open(dir.file("run.mcap"), opt);
  const uint16_t s = w.add_schema("gnc::msg::Tick", "omgidl", std::string(test::kIdl));
  std::vector<uint16_t> ch;
  for (const char* t : kTopics) ch.push_back(w.add_channel(t, "cdr", s, {{"reliability", "reliable"}}));
  w.add_metadata("gnc.scenario", {{"yaml", kYaml}});
  std::mt19937_64 rng(5);
  std::vector<uint8_t> d(48);
  for (uint32_t i = 0; i < 300; ++i) {
    for (auto& x : d) x = static_cast<uint8_t>(rng());
    w.write(ch[i % 3], i / 3 + 1, 1765540800000000000ull + 1000000ull * i, 0, d.data(), d.size());
    if (i % 100 == 99) {
      w.flush_chunk();
      u.chunk_ends.push_back(w.bytes_written());
    }
  }
  w.add_channel("gnc/silent", "cdr", s, {});
  w.add_metadata("gnc.note", {{"text", "written last"}});
  u.path = w.temp_path();
  return u;  // the writer is destroyed without close()
}

size_t find(const std::vector<uint8_t>& b, const std::string& text, size_t from = 0) {
  auto it = std::search(b.begin() + static_cast<std::ptrdiff_t>(from), b.end(), text.begin(), text.end());
  EXPECT_NE(it, b.end()) << text;
  return static_cast<size_t>(it - b.begin());
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const std::string& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

std::string joined(const RecoverResult& r) {
  std::string s;
  for (const std::string& l : r.dropped) s += "dropped: " + l + "\n";
  for (const std::string& l : r.unverified) s += "unverified: " + l + "\n";
  return s + "stop: " + r.stop_reason;
}

TEST(RecoverChecks, AnIntactUnfinishedFileLosesNothingAndKeepsTheMetadata) {
  TempDir dir;
  const std::string tmp = unfinished(dir).path;
  const RecoverResult r = recover(tmp, dir.file("out.mcap"));
  EXPECT_TRUE(r.dropped.empty()) << joined(r);
  EXPECT_TRUE(r.unverified.empty()) << joined(r);
  EXPECT_EQ(r.messages, 300u);
  EXPECT_EQ(r.schemas, 1u);
  EXPECT_EQ(r.channels, 4u);
  EXPECT_EQ(r.metadata, 2u);
  const std::vector<Metadata> m = read_metadata(dir.file("out.mcap"));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "gnc.scenario");
  EXPECT_EQ(m[0].metadata.at("yaml"), kYaml);
  EXPECT_EQ(m[1].metadata.at("text"), "written last");
  Reader out(dir.file("out.mcap"));
  EXPECT_EQ(out.statistics().metadata_count, 2u);
  EXPECT_EQ(out.channels().at(4).topic, "gnc/silent");  // ids kept when every channel is
}

TEST(RecoverChecks, ACorruptSchemaIsReplacedByItsCopyInTheFirstChunk) {
  TempDir dir;
  const std::string tmp = unfinished(dir).path;
  std::vector<uint8_t> b = test::read_bytes(tmp);
  b[find(b, "gnc::msg::Tick") + 5] ^= 0x20;  // the schema record outside chunks: "gnc::Msg::Tick"
  test::write_bytes(tmp, b);
  const RecoverResult r = recover(tmp, dir.file("out.mcap"));
  EXPECT_TRUE(mentions(r.dropped, "schema 1 fails its check record's CRC: its checked copy in the chunk at offset"))
      << joined(r);
  EXPECT_EQ(r.messages, 300u);
  const Content c = content_of(dir.file("out.mcap"));
  ASSERT_EQ(c.schemas.size(), 1u);
  EXPECT_EQ(c.schemas.begin()->first, "gnc::msg::Tick");
}

TEST(RecoverChecks, ACorruptChannelIsReplacedOrDroppedNeverKept) {
  TempDir dir;
  const std::string tmp = unfinished(dir).path;
  std::vector<uint8_t> b = test::read_bytes(tmp);
  b[find(b, "gnc/bravo") + 4] ^= 0x01;     // in the first chunk too: replaced by that copy
  b[find(b, "gnc/silent") + 4] ^= 0x01;    // written after the last chunk: no copy, dropped
  test::write_bytes(tmp, b);
  const RecoverResult r = recover(tmp, dir.file("out.mcap"));
  EXPECT_TRUE(mentions(r.dropped, "channel 2 fails its check record's CRC: its checked copy in the chunk at offset"))
      << joined(r);
  EXPECT_TRUE(mentions(r.dropped, "channel 4 fails its check record's CRC: dropped")) << joined(r);
  EXPECT_EQ(r.messages, 300u);
  const Content c = content_of(dir.file("out.mcap"));
  std::set<std::string> topics;
  for (const auto& ch : c.channels) topics.insert(std::get<0>(ch));
  EXPECT_EQ(topics, (std::set<std::string>{"gnc/alpha", "gnc/bravo", "gnc/charlie"}));
}

TEST(RecoverChecks, ACorruptMetadataRecordIsDroppedAndNamed) {
  TempDir dir;
  const std::string tmp = unfinished(dir).path;
  std::vector<uint8_t> b = test::read_bytes(tmp);
  b[find(b, "nominal_entry") + 2] ^= 0x04;  // inside the YAML text
  test::write_bytes(tmp, b);
  const RecoverResult r = recover(tmp, dir.file("out.mcap"));
  EXPECT_TRUE(mentions(r.dropped, "metadata record 'gnc.scenario' fails its check record's CRC: dropped")) << joined(r);
  EXPECT_EQ(r.metadata, 1u);
  EXPECT_EQ(r.messages, 300u);
  const std::vector<Metadata> m = read_metadata(dir.file("out.mcap"));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].name, "gnc.note");
}

// A corrupt length field breaks the framing: reading resumes at the next record that checks
// out, so the chunks after it are kept.
TEST(RecoverChecks, BrokenFramingResumesAtTheNextGoodRecord) {
  TempDir dir;
  const std::string tmp = unfinished(dir).path;
  std::vector<uint8_t> b = test::read_bytes(tmp);
  const size_t name = find(b, "gnc.scenario");     // the metadata record's name ...
  const size_t length = name - 4 - 8;              // ... after its uint64 record length
  b[length + 6] = 0x7f;                            // a length far past the end of the file
  test::write_bytes(tmp, b);
  const RecoverResult r = recover(tmp, dir.file("out.mcap"));
  EXPECT_TRUE(mentions(r.dropped, "reading resumes at offset")) << joined(r);
  EXPECT_EQ(r.messages, 300u) << joined(r);
  EXPECT_EQ(r.metadata, 1u) << joined(r);  // gnc.note; the scenario record itself is lost
  EXPECT_EQ(r.chunks_kept, 3u);
}

TEST(RecoverChecks, ADamagedChunkIsDroppedAndTheOthersKept) {
  TempDir dir;
  const Unfinished u = unfinished(dir, Compression::None);
  std::vector<uint8_t> b = test::read_bytes(u.path);
  b[(u.chunk_ends[0] + u.chunk_ends[1]) / 2] ^= 0x10;  // inside the second chunk
  test::write_bytes(u.path, b);
  const RecoverResult r = recover(u.path, dir.file("out.mcap"));
  EXPECT_EQ(r.chunks_dropped, 1u) << joined(r);
  EXPECT_EQ(r.chunks_kept, 2u) << joined(r);
  EXPECT_EQ(r.messages, 200u);
  EXPECT_EQ(r.metadata, 2u);
  EXPECT_TRUE(mentions(r.dropped, "chunk CRC mismatch")) << joined(r);
}

// A file in memory recovers exactly as the same bytes on disk (the fuzzers' entry point).
TEST(RecoverChecks, BytesInMemoryRecoverLikeTheFile) {
  TempDir dir;
  const Unfinished u = unfinished(dir);
  const RecoverResult a = recover(u.path, dir.file("a.mcap"));
  const RecoverResult b = recover(u.path, test::read_bytes(u.path), dir.file("b.mcap"));
  EXPECT_EQ(a.messages, b.messages);
  EXPECT_EQ(a.dropped, b.dropped);
  EXPECT_EQ(test::read_bytes(dir.file("a.mcap")), test::read_bytes(dir.file("b.mcap")));
  Reader in_memory("b.mcap", test::read_bytes(dir.file("b.mcap")));
  EXPECT_EQ(in_memory.verify().messages, 300u);
}

// Random damage anywhere after the header (single flips, bursts, cut lengths): recovery always
// ends with a valid file, and everything it keeps without calling it unverified is exactly what
// was written: no damaged message, schema, channel or metadata record passes as valid.
TEST(RecoverChecks, NothingDamagedPassesAsValid) {
  TempDir dir;
  const Unfinished u = unfinished(dir);
  const std::vector<uint8_t> good = test::read_bytes(u.path);
  const Content original = content_of(recover(u.path, dir.file("ref.mcap")).output);
  const size_t header_end = find(good, "gnc-mcap") + std::string("gnc-mcap 0.2").size();
  std::mt19937_64 rng(17);
  int fewer = 0, all_checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> b = good;
    const int flips = trial % 3 == 0 ? 1 : 1 + static_cast<int>(rng() % 8);
    for (int k = 0; k < flips; ++k)
      b[header_end + rng() % (b.size() - header_end)] ^= static_cast<uint8_t>(1u + rng() % 255u);
    if (trial % 10 == 9) b.resize(header_end + rng() % (b.size() - header_end));
    const RecoverResult r = recover("damaged.mcap.tmp", b, dir.file("out.mcap"));
    const Content c = content_of(dir.file("out.mcap"));
    const std::string why = "trial " + std::to_string(trial) + "\n" + joined(r);
    for (const auto& m : c.messages) ASSERT_TRUE(original.messages.count(m)) << why;
    if (r.unverified.empty()) {
      ++all_checked;
      for (const auto& s : c.schemas) ASSERT_TRUE(original.schemas.count(s)) << why;
      for (auto ch : c.channels) {
        if (std::get<1>(ch).empty()) {  // kept without its lost schema, as `dropped` says
          ASSERT_TRUE(mentions(r.dropped, std::get<0>(ch) + ") names schema")) << why;
          std::get<1>(ch) = "gnc::msg::Tick";
        }
        ASSERT_TRUE(original.channels.count(ch)) << why;
      }
      for (const auto& md : c.metadata) ASSERT_TRUE(original.metadata.count(md)) << why;
    }
    fewer += c.messages.size() < original.messages.size() ? 1 : 0;
  }
  EXPECT_GT(fewer, 100);         // the damage did hit chunks
  EXPECT_GT(all_checked, 250) << fewer;  // and left most files fully checkable
}

}  // namespace
}  // namespace gnc::mcap
