// `gnc record` reports an unusable output at once and by itself (exit 1, the message names the
// file and the system error): a full device (/dev/full), an unwritable folder (sysfs, and a
// read-only folder for a non-root user), and a disk that fills while recording (a file-size
// limit, SIGXFSZ ignored, as in tests/runtime/mcap): the recorder ends without waiting for a signal.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "cli_util.hpp"
#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/domain_lease.hpp"

namespace fs = std::filesystem;
using namespace gnc;
using namespace gnc_test;

namespace {

Command record_to(const std::string& out) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  const auto t0 = std::chrono::steady_clock::now();
  Command c = run({gnc_bin(), "record", "--domain", std::to_string(lease.domain_id()), "--out", out});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  return c;
}

}  // namespace

TEST(GncRecordErrors, FullDeviceIsReportedAtOnce) {
  const Command c = record_to("/dev/full");
  EXPECT_EQ(c.code, 1) << c.err;
  EXPECT_NE(c.err.find("/dev/full"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("No space left on device"), std::string::npos) << c.err;
}

TEST(GncRecordErrors, UnwritableFolderIsReportedAtOnce) {
  const Command c = record_to("/sys/gnc_record_test.mcap");  // refused even to root
  EXPECT_EQ(c.code, 1) << c.err;
  EXPECT_NE(c.err.find("/sys/gnc_record_test.mcap.tmp"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("Permission denied"), std::string::npos) << c.err;
}

TEST(GncRecordErrors, ReadOnlyFolderIsReportedAtOnce) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a 0555 folder; the sysfs case covers root";
  const std::string dir = fresh_dir("readonly");
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
  const Command c = record_to(dir + "/run.mcap");
  EXPECT_EQ(c.code, 1) << c.err;
  EXPECT_NE(c.err.find(dir + "/run.mcap.tmp"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("Permission denied"), std::string::npos) << c.err;
  ::chmod(dir.c_str(), 0755);
  fs::remove_all(dir);
}

TEST(GncRecordErrors, DiskFillingDuringTheRunEndsTheRecorder) {
  dds::DomainLease lease = dds::DomainLease::acquire();
  const std::string dir = fresh_dir("disk_fills");
  const std::string file = dir + "/run.mcap";
  // 400 blocks (at most 400 KiB) hold the header and schemas, not the first 1 MiB chunk.
  const int pid = spawn({"/bin/sh", "-c", "trap '' XFSZ; ulimit -f 400; exec \"$0\" \"$@\"", gnc_bin(), "record",
                         "--domain", std::to_string(lease.domain_id()), "--topics", "gnc/nav_estimate", "--compression",
                         "none", "--out", file},
                        dir + "/out.txt", dir + "/err.txt");
  dds::DdsConfig cfg;
  cfg.domain_id = lease.domain_id();
  cfg.timeout_s = 2.0;
  int code = -3;
  {
    dds::DdsBus pub(cfg, "test-publisher");
    pub.advertise(msg::Topic::NavEstimate);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (pub.matched_readers(msg::Topic::NavEstimate) < 1 && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(pub.matched_readers(msg::Topic::NavEstimate), 1) << slurp(dir + "/err.txt");
    // Batches, each acknowledged, until the recorder has gone (about 7000 samples fill a chunk).
    int st = 0;
    bool exited = false;
    try {
      for (uint32_t k = 0; k < 30000 && !(exited = ::waitpid(pid, &st, WNOHANG) == pid); ++k) {
        msg::NavEstimate n;
        n.tick = k;
        pub.publish(n);
        if (k % 500 == 499) pub.flush(5.0);
      }
    } catch (const std::exception&) {  // the recorder may be gone with samples unacknowledged
    }
    code = exited ? (WIFEXITED(st) ? WEXITSTATUS(st) : -1) : wait_exit(pid, 30.0);
  }
  // No signal was sent: the recorder ended by itself.
  EXPECT_EQ(code, 1) << slurp(dir + "/err.txt");
  const std::string err = slurp(dir + "/err.txt");
  EXPECT_NE(err.find(file + ".tmp: write failed: File too large"), std::string::npos) << err;
  fs::remove_all(dir);
}
