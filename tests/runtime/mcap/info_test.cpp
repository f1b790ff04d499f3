// The `gnc bag info` text for a file with known content.
#include <gtest/gtest.h>

#include "gnc/mcap/info.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/writer.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

TEST(Info, Formatting) {
  EXPECT_EQ(format_time_ns(1765540800123456789ull),
            "2025-12-12 12:00:00.123456789 UTC (1765540800.123456789)");
  EXPECT_EQ(format_time_ns(5), "1970-01-01 00:00:00.000000005 UTC (0.000000005)");
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(1536), "1.5 KiB");
  EXPECT_EQ(format_bytes(3u << 20), "3.0 MiB");
}

TEST(Info, TextOfAKnownFile) {
  test::TempDir dir;
  const std::string path = dir.file("run.mcap");
  Writer w;
  WriterOptions opt;
  opt.compression = Compression::Lz4;
  w.open(path, opt);
  const uint16_t s = w.add_schema("gnc::msg::Tick", "omgidl", std::string("struct Tick {};"));
  const uint16_t a = w.add_channel("/gnc/tick", "cdr", s);
  const uint16_t b = w.add_channel("/gnc/other", "cdr", 0);
  const uint8_t d[8] = {0, 1, 0, 0};
  const uint64_t t0 = 1765540800000000000ull;
  for (uint32_t i = 0; i < 3; ++i) w.write(a, i + 1, t0 + i * 500000000ull, t0, d, 8);
  w.write(b, 1, t0 + 250000000ull, t0, d, 8);
  w.flush_chunk();
  w.write(b, 2, t0 + 1500000000ull, t0, d, 8);
  w.close();
  const std::string text = info_text(Reader(path));
  const std::string expected_tail =
      "Storage id:        mcap\n"
      "Profile:           (none)\n"
      "Library:           gnc-mcap 0.2\n"
      "Duration:          1.500000000s\n"
      "Start:             2025-12-12 12:00:00.000000000 UTC (1765540800.000000000)\n"
      "End:               2025-12-12 12:00:01.500000000 UTC (1765540801.500000000)\n"
      "Messages:          5\n"
      "Chunks:            2 (lz4: 2)\n"
      "Topic information: Topic: /gnc/tick | Type: gnc::msg::Tick | Count: 3 | "
      "Serialization Format: cdr\n"
      "                   Topic: /gnc/other | Type: (no schema) | Count: 2 | "
      "Serialization Format: cdr\n";
  EXPECT_EQ(text.substr(0, 19 + path.size() + 1), "Files:             " + path + "\n");
  ASSERT_GE(text.size(), expected_tail.size());
  EXPECT_EQ(text.substr(text.size() - expected_tail.size()), expected_tail) << text;
  EXPECT_NE(text.find("Bag size:"), std::string::npos);
}

}  // namespace
}  // namespace gnc::mcap
