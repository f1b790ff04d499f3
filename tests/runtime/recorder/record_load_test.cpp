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

// A transient: the recorder is stopped (SIGSTOP) for 0.5 s, 2 s into an 8 s run, then continued;
// 10000 samples arrive meanwhile. It must lose none of them and be back, with every sample
// published so far in its file, within a bounded delay of the publisher's last write (5.5 s
// after the stop ended). A recorder that falls behind and stays behind while the publisher
// writes (docs/recording.md) is seconds behind here.
TEST(RecordLoad, RecorderStoppedForAMomentCatchesUpWhileThePublisherWrites) {
  constexpr double kBehindBound_s = 1.0;
  const Command c = run({gnc_bin(), "bench", "record", "--topics", "20", "--rate-hz", "1000", "--duration-s", "8",
                         "--compression", "none", "--stall-at-s", "2", "--stall-s", "0.5", "--progress-s", "1"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  const std::vector<std::string> r = row(c.out, "none ");
  ASSERT_GE(r.size(), 8u) << c.out << c.err;
  EXPECT_EQ(r[1], "160000") << c.out;  // published
  EXPECT_EQ(r[2], "160000") << c.out;  // recorded
  const double behind_s = std::stod(r[7]);
  std::cout << "behind when the publisher stopped: " << behind_s << " s\n";
  EXPECT_LE(behind_s, kBehindBound_s) << c.out;
}
