// Only a regular file within its kind's size limit is read: a directory, a FIFO (without a
// writer: opening it must not block), /dev/zero (reading it would never end) and a file over the
// limit (checked before a byte is read) are refused with a message naming the path.
#include "temp_dir.hpp"
#include "gnc/input_file/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>

namespace gnc::input_file {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ReadsARegularFile) {
  const gnc::test::TempDir d("input_file_test");
  const fs::path p = d.path / "s.yaml";
  std::ofstream(p) << "seed: 1\n";
  EXPECT_EQ(read(p.string(), Kind::Scenario), "seed: 1\n");
  File f(p.string(), Kind::Scenario);
  EXPECT_EQ(f.size(), 8u);
}

TEST(InputFile, RefusesADirectory) {
  const gnc::test::TempDir d("input_file_test");
  const std::string e = error_of([&] { read(d.path.string(), Kind::Scenario); });
  EXPECT_EQ(e, d.path.string() + ": a directory, not a regular file: refused as a scenario file");
}

TEST(InputFile, RefusesAFifoWithoutBlocking) {
  const gnc::test::TempDir d("input_file_test");
  const fs::path p = d.path / "fifo.csv";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of([&] { read(p.string(), Kind::Table); });  // no writer: open() would wait for one
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_EQ(e, p.string() + ": a FIFO, not a regular file: refused as a table file");
}

TEST(InputFile, RefusesACharacterDevice) {
  const std::string e = error_of([] { read("/dev/zero", Kind::Catalog); });
  EXPECT_EQ(e, "/dev/zero: a character device, not a regular file: refused as a catalog file");
}

TEST(InputFile, RefusesAFileOverTheLimitBeforeReadingIt) {
  const gnc::test::TempDir d("input_file_test");
  const fs::path p = d.path / "big.yaml";
  { std::ofstream(p) << "seed: 1\n"; }
  fs::resize_file(p, 31u * 1024u * 1024u);  // sparse: 31 MiB without writing them
  const std::string e = error_of([&] { read(p.string(), Kind::Scenario); });
  EXPECT_EQ(e, p.string() + ": 31.0 MiB, larger than the 1 MiB a scenario file may have");
  fs::resize_file(p, max_bytes(Kind::Scenario));  // at the limit: read
  EXPECT_EQ(read(p.string(), Kind::Scenario).size(), max_bytes(Kind::Scenario));
}

TEST(InputFile, MissingFileNamesThePath) {
  const std::string e = error_of([] { read("/nonexistent/t.csv", Kind::Table); });
  EXPECT_EQ(e, "/nonexistent/t.csv: cannot open the table file: No such file or directory");
}

TEST(InputFile, LimitsOfEachKind) {
  EXPECT_EQ(limit_text(Kind::Scenario), "1 MiB");
  EXPECT_EQ(limit_text(Kind::Table), "16 MiB");
  EXPECT_EQ(limit_text(Kind::Catalog), "1 GiB");
  EXPECT_EQ(limit_text(Kind::Recording), "4 GiB");
}

}  // namespace
}  // namespace gnc::input_file
