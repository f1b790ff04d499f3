#include "gnc/launch/in_process.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/scenario/load.hpp"

using namespace gnc;

namespace {
scenario::Scenario nominal() { return scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml"); }
}  // namespace

TEST(InProcessRun, NominalTracksTheReference) {
  const launch::InProcessRun r = launch::run_in_process(nominal());
  std::printf("%s", r.summary_json.c_str());
  EXPECT_EQ(r.summary.result.status, msg::RunStatus::Completed);
  EXPECT_LT(r.summary.miss.horizontal_km, 1.0);
}
