// The recorder load test, bounded for CI: 20 topics x 1 kHz over DDS on a leased loopback
// domain, recorded by `gnc record` in another process (gnc bench record): every published sample
// of every topic is in the file (exit 0, reliability 100 %), also when the recorder process is
// stopped for a moment while the publisher writes. The full 60 s version is `gnc bench record`
// (docs/recording.md).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"

using namespace gnc_test;

namespace {

// The whitespace-separated fields of the first line of out that starts with prefix.
std::vector<std::string> row(const std::string& out, const std::string& prefix) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) {
      std::istringstream f(line);
      std::vector<std::string> v;
      for (std::string w; f >> w;) v.push_back(w);
      return v;
    }
  return {};
}

}  // namespace

TEST(RecordLoad, TwentyTopicsAtOneKilohertzLoseNothing) {
  const Command c = run({gnc_bin(), "bench", "record", "--topics", "20", "--rate-hz", "1000", "--duration-s", "3",
                         "--compression", "zstd"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  // 20 topics x 3000 samples, all recorded.
  EXPECT_NE(c.out.find("zstd   60000      60000      100.000000"), std::string::npos) << c.out << c.err;
  EXPECT_EQ(c.out.find("INCOMPLETE"), std::string::npos) << c.out;
}

// `gnc bench record` of 20 topics x 1 kHz x duration_s (codec none) with the recorder stopped
// 2 s in for stall_s, and the fields of its row: published [1], recorded [2], written/s [5],
// behind s [7].
struct StalledRun {
  Command c;
  std::vector<std::string> row;
  std::string text() const { return c.out + c.err; }
};
StalledRun stalled_run(const std::string& duration_s, const std::string& stall_s) {
  StalledRun s{run({gnc_bin(), "bench", "record", "--topics", "20", "--rate-hz", "1000", "--duration-s", duration_s,
                    "--compression", "none", "--stall-at-s", "2", "--stall-s", stall_s, "--progress-s", "1"}),
               {}};
  s.row = row(s.c.out, "none ");
  return s;
}

constexpr double kBehindBound_s = 1.0;

// Exit 0, all `published` samples recorded, at most kBehindBound_s behind at the end.
void expect_caught_up(const StalledRun& s, const std::string& published) {
  EXPECT_EQ(s.c.code, 0) << s.text();
  ASSERT_GE(s.row.size(), 8u) << s.text();
  EXPECT_EQ(s.row[1], published) << s.text();
  EXPECT_EQ(s.row[2], published) << s.text();
  std::cout << "written/s " << s.row[5] << ", behind when the publisher stopped: " << s.row[7] << " s\n";
  EXPECT_LE(std::stod(s.row[7]), kBehindBound_s) << s.text();
}

// A transient: the recorder is stopped (SIGSTOP) for 0.5 s, 2 s into an 8 s run, then continued;
// 10000 samples arrive meanwhile. It must lose none of them and be back, with every sample
// published so far in its file, within a bounded delay of the publisher's last write (5.5 s
// after the stop ended). A recorder that falls behind and stays behind while the publisher
// writes (docs/recording.md) is seconds behind here.
TEST(RecordLoad, RecorderStoppedForAMomentCatchesUpWhileThePublisherWrites) {
  expect_caught_up(stalled_run("8", "0.5"), "160000");
}

// A stop longer than the shared-memory buffers hold (1 s: 20000 samples, 16384 buffers): some
// samples are lost on the way and repaired by the writers, and meanwhile the recorder holds the
// samples that came after each gap. It must still catch up, and the publisher must keep its rate
// (written/s within 5 % of offered/s; behind a recorder that did not recover it wrote 14-18 k/s).
TEST(RecordLoad, RecorderStoppedLongerThanTheBuffersHoldCatchesUpWithoutSlowingThePublisher) {
  const StalledRun s = stalled_run("9", "1");
  expect_caught_up(s, "180000");
  if (s.row.size() >= 8) {
    EXPECT_GE(std::stod(s.row[5]), 0.95 * 20000) << s.text();  // written/s
  }
}

TEST(RecordLoad, AStopThatDoesNotEndBeforeThePublisherIsBadUsage) {
  const Command c = run({gnc_bin(), "bench", "record", "--duration-s", "2", "--stall-at-s", "1.8", "--stall-s", "0.5"});
  EXPECT_EQ(c.code, 2) << c.out << c.err;
  EXPECT_NE(c.err.find("must end before the publisher does"), std::string::npos) << c.err;
  EXPECT_EQ(c.out.find("recording"), std::string::npos) << c.out;  // nothing started
}
