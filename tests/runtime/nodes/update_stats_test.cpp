// The per-run tally of the sensitivity updates (update_stats.hpp).
#include "gnc/nodes/update_stats.hpp"

#include <gtest/gtest.h>

using gnc::nodes::UpdateStats;
using gnc::trajectory_update::parse_verdict;
using gnc::trajectory_update::verdict_text;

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
