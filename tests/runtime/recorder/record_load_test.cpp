// The recorder load test, bounded for CI: 20 topics x 1 kHz x 3 s over DDS on a leased
// loopback domain, recorded by `gnc record` in another process (gnc bench record): every
// published sample of every topic is in the file (exit 0, reliability 100 %). The full 60 s
// version is `gnc bench record` (docs/recording.md).
#include <gtest/gtest.h>

#include "cli_util.hpp"

using namespace gnc_test;

TEST(RecordLoad, TwentyTopicsAtOneKilohertzLoseNothing) {
  const Command c = run({gnc_bin(), "bench", "record", "--topics", "20", "--rate-hz", "1000", "--duration-s", "3",
                         "--compression", "zstd"});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  // 20 topics x 3000 samples, all recorded.
  EXPECT_NE(c.out.find("zstd   60000      60000      100.000000"), std::string::npos) << c.out << c.err;
  EXPECT_EQ(c.out.find("INCOMPLETE"), std::string::npos) << c.out;
}
