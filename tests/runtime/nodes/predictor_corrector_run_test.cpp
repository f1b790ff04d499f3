// The predictor-corrector guidance flown in process on the nominal entry
// (scenarios/mpl_predictor_corrector.yaml, docs/predictor_corrector.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "gnc/launch/in_process.hpp"
#include "gnc/scenario/load.hpp"

using namespace gnc;

// One plan at start and one per 10 s slot, all flown by the tracker; the run ends at the stop
// energy within a few km of the target with the chute dynamic pressure below 550 Pa.
TEST(PredictorCorrectorRun, NominalEndsNearTheTarget) {
  const scenario::Scenario s =
      scenario::load_scenario(std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_predictor_corrector.yaml");
  const launch::InProcessRun r = launch::run_in_process(s);
  const nodes::RunSummary& m = r.summary;
  std::printf("miss %.3f km (downrange %.3f, crossrange %.3f, altitude %.3f), %u references, %u flown, %u ticks\n",
              m.miss.horizontal_km, m.miss.downrange_km, m.miss.crossrange_km, m.miss.altitude_km, m.references,
              m.references_flown, m.ticks);
  EXPECT_EQ(m.result.status, msg::RunStatus::Completed) << m.result.message;
  EXPECT_LT(m.miss.horizontal_km, 3.0);
  EXPECT_GT(m.references, 20u);
  EXPECT_GT(m.references_flown, 20u);
  EXPECT_EQ(m.updates.accepted + m.updates.rejected, 0u);  // source Fixed: not counted as Theta updates
}
