// The verdict text of a sensitivity update (update_verdict.hpp): round trip of outcome and tau,
// texts without a tau.
#include "gnc/trajectory_update/update_verdict.hpp"

#include <gtest/gtest.h>

using namespace gnc::trajectory_update;

TEST(UpdateVerdict, OutcomeAndTauRoundTrip) {
  const Verdict v = parse_verdict(verdict_text("iteration limit", 0.3125));
  EXPECT_EQ(v.outcome, "iteration limit");
  EXPECT_DOUBLE_EQ(v.tau, 0.3125);
  EXPECT_EQ(verdict_text("converged", 0.0), "converged (tau 0.0000)");
}

TEST(UpdateVerdict, TextWithoutTauIsTheOutcome) {
  EXPECT_EQ(parse_verdict("catalog nominal").outcome, "catalog nominal");
  EXPECT_EQ(parse_verdict("catalog nominal").tau, -1.0);
  EXPECT_EQ(parse_verdict("odd (tau x)").outcome, "odd (tau x)");
  EXPECT_EQ(parse_verdict("").outcome, "");
}
