#include "gnc/launch/in_process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/load.hpp"

using namespace gnc;

namespace {
scenario::Scenario nominal() { return scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml"); }
}  // namespace

TEST(InProcessRun, NominalTracksTheReference) {
  const launch::InProcessRun r = launch::run_in_process(nominal());
  EXPECT_EQ(r.summary.result.status, msg::RunStatus::Completed);
  EXPECT_LT(r.summary.miss.horizontal_km, 1.0);
}

// Open loop: the drag tracker is bypassed, the commanded bank is the scenario's constant, the
// realised bank settles on it, and no reference is published.
TEST(InProcessRun, OpenLoopFliesTheScheduledBank) {
  const scenario::Scenario s = scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_open_loop.yaml");
  const launch::InProcessRun r = launch::run_in_process(s);
  EXPECT_EQ(r.summary.result.status, msg::RunStatus::Completed);
  EXPECT_EQ(r.summary.references, 0u);
  const double bank = scenario::open_loop_bank_deg(s.guidance.open_loop, 100.0);
  // Row 1000 (t = 100 s) of the CSV: bank_cmd_deg and bank_deg are columns 8 and 9.
  std::size_t line_start = 0;
  for (int i = 0; i < 1001; ++i) line_start = r.trajectory_csv.find('\n', line_start) + 1;
  std::vector<double> cols;
  std::size_t p = line_start;
  for (int c = 0; c < 9; ++c) {
    const std::size_t q = r.trajectory_csv.find(',', p);
    cols.push_back(std::stod(r.trajectory_csv.substr(p, q - p)));
    p = q + 1;
  }
  EXPECT_DOUBLE_EQ(cols[0], 100.0);
  EXPECT_DOUBLE_EQ(cols[7], bank);
  EXPECT_NEAR(cols[8], bank, 1e-3);
}
