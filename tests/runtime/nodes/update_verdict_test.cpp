// The verdict text of a sensitivity update (update_verdict.hpp): round trip of outcome and tau,
// texts without a tau, and the per-run counts.
#include "gnc/nodes/update_verdict.hpp"

#include <gtest/gtest.h>

using namespace gnc::nodes;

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

TEST(UpdateVerdict, StatsCountEveryUpdateOnce) {
  UpdateStats s;
  s.add(parse_verdict(verdict_text("converged", 0.1)), true, 100);
  s.add(parse_verdict(verdict_text("active set changed", 0.4)), false, 200);
  s.add(parse_verdict(verdict_text("converged", 0.2)), true, 300);
  s.add(parse_verdict(verdict_text("iteration limit", 0.5)), false, 400);
  EXPECT_EQ(s.accepted, 2u);
  EXPECT_EQ(s.rejected, 2u);
  EXPECT_EQ(s.outcomes.at("converged"), 2u);
  EXPECT_EQ(s.outcomes.at("active set changed"), 1u);
  EXPECT_EQ(s.outcomes.at("iteration limit"), 1u);
  EXPECT_DOUBLE_EQ(s.tau_last, 0.5);
  EXPECT_DOUBLE_EQ(s.tau_last_accepted, 0.2);
  EXPECT_EQ(s.tick_last_accepted, 300u);
}
