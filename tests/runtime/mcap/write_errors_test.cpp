// Write errors are reported at once, with the path and the errno text.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <functional>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/writer.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

void expect_error(const std::function<void()>& f, const std::string& path,
                  const std::string& text) {
  try {
    f();
    FAIL() << "no error for " << path;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(text), std::string::npos) << what;
  }
}

TEST(WriteErrors, FullDeviceFailsAtOpen) {
  Writer w;
  WriterOptions opt;
  opt.write_in_place = true;
  expect_error([&] { w.open("/dev/full", opt); }, "/dev/full", "No space left on device");
}

TEST(WriteErrors, FullDeviceLeavesWriterFailed) {
  Writer w;
  WriterOptions opt;
  opt.write_in_place = true;
  EXPECT_THROW(w.open("/dev/full", opt), Error);
  expect_error([&] { w.add_channel("/x", "cdr", 0); }, "/dev/full", "earlier error");
}

// A disk that fills during the run: a file size limit (RLIMIT_FSIZE, SIGXFSZ ignored) makes a
// chunk write fail part-way; the write that flushes that chunk reports it.
TEST(WriteErrors, DiskFillsDuringTheRun) {
  test::TempDir dir;
  struct rlimit old {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit lim = old;
  lim.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &lim), 0);
  Writer w;
  WriterOptions opt;
  opt.compression = Compression::None;
  opt.chunk.bytes = 4096;
  w.open(dir.file("a.mcap"), opt);
  const uint16_t ch = w.add_channel("/x", "cdr", 0);
  std::vector<uint8_t> payload(200, 1);
  int written = 0;
  try {
    for (; written < 100000; ++written) w.write(ch, written, written, written, payload.data(), 200);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("a.mcap.tmp")), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_GT(written, 100);
  EXPECT_LT(written, 64 * 1024 / 200);  // reported at the first chunk that does not fit
  EXPECT_THROW(w.close(), Error);
}

TEST(WriteErrors, UnwritableFolder) {
  // sysfs refuses new files even to root (a chmod 0555 folder would not stop root).
  Writer w;
  expect_error([&] { w.open("/sys/gnc_test.mcap"); }, "/sys/gnc_test.mcap.tmp",
               "Permission denied");
}

TEST(WriteErrors, MissingFolder) {
  test::TempDir dir;
  Writer w;
  const std::string p = dir.file("no/such/dir/run.mcap");
  expect_error([&] { w.open(p); }, p, "No such file or directory");
}

TEST(WriteErrors, RenameFailureIsReportedAtClose) {
  test::TempDir dir;
  const std::string p = dir.file("taken.mcap");
  std::filesystem::create_directories(p + "/inside");  // a non-empty folder holds the name
  Writer w;
  w.open(p);
  test::write_sample(w, 1, 10);
  expect_error([&] { w.close(); }, p, "cannot rename");
  EXPECT_TRUE(std::filesystem::exists(p + ".tmp"));  // the data is kept for recovery
}

TEST(WriteErrors, UseAfterCloseAndBeforeOpen) {
  test::TempDir dir;
  Writer w;
  EXPECT_THROW(w.add_channel("/x", "cdr", 0), Error);
  w.open(dir.file("a.mcap"));
  w.close();
  expect_error([&] { w.flush_chunk(); }, dir.file("a.mcap"), "not open");
}

}  // namespace
}  // namespace gnc::mcap
