// Two-degree-of-freedom guidance end to end (scenarios/mpl_two_dof.yaml): the trajectory-update
// node runs Theta every 10 s on the real sensitivity catalog and the drag tracker follows the
// newest accepted trajectory. The catalog is `auto`: the first run on a machine prepares it
// (Algorithm 2, about 2 minutes on 2 cores) into the cache (catalog_cache/catalog_cache.hpp); later runs read
// it. Figures and what limits them: docs/two_dof.md.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/scenario/load.hpp"

using namespace gnc;
namespace fs = std::filesystem;

namespace {

const std::string kScenario = std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_two_dof.yaml";
const std::string kHybrid = std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_hybrid.yaml";

// The scenario file with `extra` appended, its `auto` catalog resolved as the launcher does.
scenario::Scenario parse_with(const std::string& path, const std::string& extra) {
  std::ifstream f(path);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  scenario::Scenario s = scenario::parse_scenario(text + extra, path, std::string(GNC_SOURCE_DIR) + "/scenarios");
  s.guidance.trajectory_update.catalog = catalog_cache::resolve_catalog_file(s);
  return s;
}
scenario::Scenario two_dof(const std::string& extra = "") { return parse_with(kScenario, extra); }

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// `gnc launch` over DDS and in process give the same trajectory.csv, bit for bit (Theta updates
// and fallback plans included).
void expect_distributed_equals_in_process(const std::string& scenario) {
  const fs::path base = fs::temp_directory_path() / ("gnc_two_dof_test_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string gnc = std::string(GNC_BIN_DIR) + "/gnc launch " + scenario;
  ASSERT_EQ(std::system((gnc + " --out " + (base / "dds").string() + " >/dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(std::system((gnc + " --in-process --out " + (base / "inproc").string() + " >/dev/null 2>&1").c_str()), 0);
  const std::string a = slurp(base / "dds" / "trajectory.csv"), b = slurp(base / "inproc" / "trajectory.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  fs::remove_all(base);
}

}  // namespace

TEST(TwoDof, NominalEntryFliesTheUpdatedTrajectories) {
  const launch::InProcessRun r = launch::run_in_process(two_dof());
  ASSERT_EQ(r.summary.result.status, msg::RunStatus::Completed) << r.summary.result.message;
  // One reference per 10 s plus the catalog's nominal at start; several of them accepted and flown.
  EXPECT_GE(r.summary.references, 20u);
  EXPECT_GE(r.summary.references_flown, 5u);
  EXPECT_LT(r.summary.references_flown, r.summary.references);  // some updates are rejected
  // Every update is counted once by its Theta outcome (guidance.update_outcomes).
  const nodes::UpdateStats& u = r.summary.updates;
  unsigned counted = 0;
  for (const auto& [reason, n] : u.outcomes) counted += n;
  EXPECT_EQ(counted, r.summary.references - 1u);  // all but the catalog nominal at start
  EXPECT_EQ(u.accepted + u.rejected, counted);
  EXPECT_EQ(u.outcomes.count("converged") ? u.outcomes.at("converged") : 0u, u.accepted);
  EXPECT_GT(u.rejected, 0u);
  // Updates 1-7 (10-70 s) converge; with the bank state bounded at +-180 deg the 70 s one was
  // rejected on that bound (docs/two_dof.md "Measured: why updates fail").
  EXPECT_GE(u.accepted, 7u);
  EXPECT_GE(u.accepted + 1u, r.summary.references_flown);  // flown: the accepted and the nominal
  EXPECT_GT(u.tau_last_accepted, 0.0);
  EXPECT_LE(r.summary.result.dynamic_pressure_pa, 550.0);      // chute opening (issue 2)
  // Not yet the issue-2 1 km: the nominal two-DOF run ends about 14 km short (docs/two_dof.md).
  EXPECT_LT(r.summary.miss.horizontal_km, 25.0);
  EXPECT_LT(r.summary.peaks.dynamic_pressure_kpa, 17.0);
  EXPECT_LT(r.summary.peaks.load_factor_g, 15.0);
}

TEST(TwoDof, PerturbedEntryBeatsTheFixedReference) {
  // Entry offsets of Table 6.3 size (altitude +1.2 km, longitude +0.164 deg, velocity +0.8 m/s)
  // in an atmosphere thinner aloft (halfway to cold-clear). The fixed reference is the same
  // catalog's nominal, never updated (fixed_reference: catalog).
  const std::string perturbed =
      "\nperturbations: {altitude_m: 1200, longitude_deg: 0.164, velocity_mps: 0.8}\natmosphere: {blend: -0.5}\n";
  scenario::Scenario s2 = two_dof(perturbed);
  scenario::Scenario s1 = s2;
  s1.guidance.trajectory_update.mode = scenario::UpdateMode::Fixed;
  const launch::InProcessRun fixed = launch::run_in_process(s1);
  const launch::InProcessRun updated = launch::run_in_process(s2);
  ASSERT_EQ(fixed.summary.result.status, msg::RunStatus::Completed);
  ASSERT_EQ(updated.summary.result.status, msg::RunStatus::Completed);
  EXPECT_EQ(fixed.summary.references, 1u);
  EXPECT_GE(updated.summary.references_flown, 3u);
  EXPECT_LT(updated.summary.miss.horizontal_km, fixed.summary.miss.horizontal_km);
  // Chute dynamic pressure: 546 Pa with the first online update, 564 Pa with the capped tracker
  // and the folded mass factor, 529 Pa with the lateral target and the v_f bound activation on
  // (miss 1.46 km, the fixed reference 39.9 km; docs/results/two_dof.md).
  EXPECT_LE(updated.summary.result.dynamic_pressure_pa, 550.0);
}

TEST(TwoDof, DistributedEqualsInProcess) { expect_distributed_equals_in_process(kScenario); }

// scenarios/mpl_hybrid.yaml (sensitivity.predictor_corrector_fallback): every update Theta
// rejects is followed, in the same slot, by the predictor-corrector's plan, which the tracker
// flies. A steep, low, slow entry in a denser atmosphere: alone, Theta's full step is rejected at
// all 24 updates and the run flies the catalog nominal to 22.7 km short; with the fallback the
// vehicle stays near the plans, 9 of 25 full steps converge and it ends 0.72 km off (measured).
TEST(TwoDof, PredictorCorrectorFallbackReplacesEveryRejectedUpdate) {
  const std::string steep = "\nperturbations: {altitude_m: -1500, flight_path_deg: -0.6, velocity_mps: -60}\n"
                            "atmosphere: {blend: 0.5}\n";
  const scenario::Scenario hybrid = parse_with(kHybrid, steep);
  scenario::Scenario theta_only = hybrid;
  theta_only.guidance.trajectory_update.sensitivity.predictor_corrector_fallback = false;
  const launch::InProcessRun with = launch::run_in_process(hybrid);
  const launch::InProcessRun without = launch::run_in_process(theta_only);
  ASSERT_EQ(with.summary.result.status, msg::RunStatus::Completed) << with.summary.result.message;
  ASSERT_EQ(without.summary.result.status, msg::RunStatus::Completed) << without.summary.result.message;
  const nodes::UpdateStats& u = with.summary.updates;
  EXPECT_GT(u.accepted, 0u);  // Theta still flies where its full step converges
  EXPECT_GT(u.rejected, 0u);
  // The catalog nominal, one Theta result per slot, one plan per rejection.
  EXPECT_EQ(with.summary.references, 1u + u.accepted + 2u * u.rejected);
  EXPECT_EQ(without.summary.references, 1u + without.summary.updates.accepted + without.summary.updates.rejected);
  EXPECT_GT(with.summary.references_flown, u.accepted + 1u);  // fallback plans were flown
  EXPECT_LT(with.summary.miss.horizontal_km, 0.25 * without.summary.miss.horizontal_km);
  EXPECT_LT(with.summary.miss.horizontal_km, 5.0);
}

TEST(TwoDof, PredictorCorrectorFallbackDistributedEqualsInProcess) { expect_distributed_equals_in_process(kHybrid); }
