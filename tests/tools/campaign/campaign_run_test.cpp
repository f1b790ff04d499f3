// Campaign runs end to end: threads do not change the rows, --case K reproduces the row of K,
// shards merged equal the unsharded run, --transport dds reproduces the in-process rows, and a
// failing case is reported with its seed while the rest complete; histories and figures.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "gnc/campaign/campaign_cli.hpp"
#include "gnc/campaign/case_row.hpp"
#include "gnc/campaign/history.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/output_dir.hpp"
#include "gnc/nodes/run_scenario.hpp"

namespace fs = std::filesystem;
namespace gc = gnc::campaign;

namespace {

std::string base_scenario() { return std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_montecarlo.yaml"; }
std::string gnc() { return std::string(GNC_BIN_DIR) + "/gnc"; }

fs::path dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gnc_campaign_test_" + std::to_string(::getpid()) + "_" + name);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

int run(const std::string& args) {
  const int st = std::system((gnc() + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

constexpr size_t kModes = 5;  // the default --modes (McOptions::modes)

// summary.json without the wall time.
nlohmann::json stable_summary(const fs::path& p) {
  nlohmann::json j = nlohmann::json::parse(slurp(p));
  j.erase("wall_s");
  return j;
}

// The 4-case campaign of the five default modes on 2 threads, run once for the tests below.
class Campaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    full_ = dir("full");
    fs::remove_all(full_);
    rc_ = run("mc " + base_scenario() + " --cases 4 --jobs 2 --out " + full_.string());
  }
  static void TearDownTestSuite() { fs::remove_all(full_); }
  static fs::path full_;
  static int rc_;
};
fs::path Campaign::full_;
int Campaign::rc_ = -1;

}  // namespace

TEST_F(Campaign, FourCasesBothModesComplete) {
  ASSERT_EQ(rc_, 0);
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(full_ / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 4 * kModes);
  const char* const modes[] = {"two_dof", "fixed_reference", "open_loop", "predictor_corrector", "hybrid"};  // the default --modes
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].index, i / kModes);
    EXPECT_EQ(rows[i].mode, modes[i % kModes]);
    EXPECT_TRUE(rows[i].completed) << rows[i].message;
    EXPECT_EQ(rows[i].seed, gc::case_seed(2026, rows[i].index));
  }
  // Written rows parse back to the same text.
  std::string again = gc::csv_header();
  for (const gc::CaseRow& r : rows) again += gc::csv_row(r);
  EXPECT_EQ(again, slurp(full_ / "cases.csv"));
  const nlohmann::json s = nlohmann::json::parse(slurp(full_ / "summary.json"));
  EXPECT_EQ(s.at("cases"), 4);
  for (const char* m : modes) {
    const auto& mj = s.at("modes").at(m);
    EXPECT_EQ(mj.at("completed"), 4);
    for (const char* q : {"horizontal_km", "downrange_km", "crossrange_km", "altitude_km", "velocity_mps"})
      for (const char* k : {"mean", "std", "p50", "p95", "p99", "p997", "max"}) EXPECT_TRUE(mj.at(q).contains(k));
    EXPECT_TRUE(mj.contains("constraint_violations"));
    EXPECT_TRUE(mj.contains("chute_q_over_limit"));
    EXPECT_TRUE(mj.contains("chute_q_target_over_limit"));
    EXPECT_TRUE(mj.contains("chute_q_over_550"));
    EXPECT_NEAR(mj.at("chute_q_limit_pa").get<double>(), 722.9, 0.1);  // the derived default (6.2)
    EXPECT_GT(mj.at("chute_mach").at("p50").get<double>(), 1.0);
  }
  // Every row carries the parachute limit it was judged against and the Mach number at the stop
  // (the last trajectory row's): supersonic, near the thesis's 2.2 at 430 m/s.
  for (const gc::CaseRow& r : rows) {
    EXPECT_EQ(r.chute_q_limit_pa, rows[0].chute_q_limit_pa);
    EXPECT_GT(r.chute_mach, 1.5) << r.mode;
    EXPECT_LT(r.chute_mach, 3.0) << r.mode;
    EXPECT_EQ(r.chute_q_over_limit(), r.chute_q_pa > r.chute_q_limit_pa);
  }
  EXPECT_FALSE(s.contains("ratios_to_oracle"));
  EXPECT_FALSE(fs::exists(full_ / "preparation.csv"));
  EXPECT_TRUE(s.at("ratios").contains("fixed_reference/two_dof"));
  EXPECT_TRUE(s.at("ratios").contains("open_loop/two_dof"));
  EXPECT_TRUE(s.at("ratios").contains("predictor_corrector/two_dof"));
  EXPECT_TRUE(s.at("ratios").contains("hybrid/two_dof"));
  // The first 20 cases (default --histories) keep their 1 Hz histories; the figures are written.
  const std::vector<gc::History> hs = gc::parse_histories_csv(slurp(full_ / "histories.csv"), "histories.csv");
  ASSERT_EQ(hs.size(), 4 * kModes);
  for (size_t i = 0; i < hs.size(); ++i) {
    EXPECT_EQ(hs[i].index, rows[i].index);
    EXPECT_EQ(hs[i].mode, rows[i].mode);
    EXPECT_GT(hs[i].size(), 100u);
    EXPECT_NEAR(hs[i].columns[gc::kTime].back(), rows[i].time_s, 0.11);
    EXPECT_NEAR(hs[i].columns[gc::kTime][1] - hs[i].columns[gc::kTime][0], 1.0, 0.05);
  }
  for (const char* png : {"footprint.png", "ellipses.png", "miss_cdf.png", "peaks.png", "states_open_loop.png",
                          "path_constraints_fixed_reference.png"})
    EXPECT_EQ(slurp(full_ / png).substr(0, 4), "\x89PNG") << png;
}

TEST_F(Campaign, PlotCommandRedrawsFromTheFolder) {
  ASSERT_EQ(rc_, 0);
  const fs::path d = dir("plots");
  fs::remove_all(d);
  // The new folder is gnc's (its .gnc-output marker): figures only besides, and it may be redrawn.
  for (int pass = 0; pass < 2; ++pass) {
    ASSERT_EQ(run("mc plot " + full_.string() + " --out " + d.string()), 0) << "pass " << pass;
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.path().filename() == gnc::launch::kOutputMarker) continue;
      ++n;
      EXPECT_EQ(slurp(e.path()).substr(0, 4), "\x89PNG") << e.path();
    }
    EXPECT_EQ(n, 4 + 2 * kModes);  // 4 campaign figures + 2 history figures per mode
    EXPECT_TRUE(fs::exists(d / gnc::launch::kOutputMarker));
  }
  EXPECT_EQ(run("mc plot " + dir("nonexistent").string()), 2);
  // A folder gnc did not write is refused, and what it holds is left as it was.
  const fs::path foreign = dir("plots_foreign");
  fs::remove_all(foreign);
  fs::create_directories(foreign);
  std::ofstream(foreign / "footprint.png") << "not gnc's";
  EXPECT_EQ(run("mc plot " + full_.string() + " --out " + foreign.string()), 2);
  EXPECT_EQ(slurp(foreign / "footprint.png"), "not gnc's");
  EXPECT_FALSE(fs::exists(foreign / gnc::launch::kOutputMarker));
  fs::remove_all(foreign);
  fs::remove_all(d);
}

TEST_F(Campaign, HistoriesAreBoundedAndPlotsOptional) {
  ASSERT_EQ(rc_, 0);
  const fs::path d = dir("histories1");
  fs::remove_all(d);
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 2 --histories 1 --no-plots --modes open_loop --out " + d.string()), 0);
  const std::vector<gc::History> hs = gc::parse_histories_csv(slurp(d / "histories.csv"), "histories.csv");
  ASSERT_EQ(hs.size(), 1u);
  EXPECT_EQ(hs[0].index, 0u);
  EXPECT_FALSE(fs::exists(d / "footprint.png"));
  fs::remove_all(d);
}

TEST_F(Campaign, OneThreadGivesTheSameRowsAsTwo) {
  ASSERT_EQ(rc_, 0);
  const fs::path one = dir("jobs1");
  fs::remove_all(one);
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 4 --jobs 1 --out " + one.string()), 0);
  EXPECT_EQ(slurp(one / "cases.csv"), slurp(full_ / "cases.csv"));
  EXPECT_EQ(stable_summary(one / "summary.json"), stable_summary(full_ / "summary.json"));
  fs::remove_all(one);
}

TEST_F(Campaign, CaseKReproducesItsRowBitIdentically) {
  ASSERT_EQ(rc_, 0);
  const fs::path one = dir("case2");
  fs::remove_all(one);
  ASSERT_EQ(run("mc " + base_scenario() + " --case 2 --out " + one.string()), 0);
  const std::vector<std::string> all = lines(slurp(full_ / "cases.csv"));
  const std::vector<std::string> two = lines(slurp(one / "cases.csv"));
  ASSERT_EQ(two.size(), 1 + kModes);
  for (size_t i = 1; i <= kModes; ++i) EXPECT_EQ(two[i], all[2 * kModes + i]);  // header, cases 0 and 1, case 2
  fs::remove_all(one);
}

// --scenarios writes what each run flew: launched alone, the file gives the row's outcome.
TEST_F(Campaign, WrittenScenariosFlyTheirRows) {
  ASSERT_EQ(rc_, 0);
  const fs::path one = dir("scenarios");
  fs::remove_all(one);
  ASSERT_EQ(run("mc " + base_scenario() + " --case 1 --modes open_loop,two_dof --scenarios --no-plots --out " +
                one.string()),
            0);
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(one / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const gc::CaseRow& r : rows) {
    const fs::path yaml = one / "scenarios" / ("case_1_" + r.mode + ".yaml");
    ASSERT_TRUE(fs::exists(yaml)) << yaml;
    const gnc::launch::InProcessRun run = gnc::launch::run_in_process(gnc::nodes::load_run_scenario(yaml.string()));
    EXPECT_EQ(run.summary.miss.horizontal_km, r.miss.horizontal_km) << r.mode;
    EXPECT_EQ(run.summary.result.dynamic_pressure_pa, r.chute_q_pa) << r.mode;
    EXPECT_EQ(run.summary.updates.accepted, r.updates_accepted) << r.mode;
  }
  fs::remove_all(one);
}

TEST_F(Campaign, ShardsMergedEqualTheUnshardedRunOnOneThread) {
  ASSERT_EQ(rc_, 0);
  const fs::path a = dir("shard0"), b = dir("shard1"), m = dir("merged");
  for (const fs::path& d : {a, b, m}) fs::remove_all(d);
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 4 --jobs 1 --shard 0/2 --out " + a.string()), 0);
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 4 --jobs 1 --shard 1/2 --out " + b.string()), 0);
  EXPECT_EQ(lines(slurp(a / "cases.csv")).size(), 1 + 2 * kModes);
  ASSERT_EQ(run("mc merge " + b.string() + " " + a.string() + " --out " + m.string()), 0);
  EXPECT_EQ(slurp(m / "cases.csv"), slurp(full_ / "cases.csv"));
  EXPECT_EQ(stable_summary(m / "summary.json"), stable_summary(full_ / "summary.json"));
  // The same shard twice is refused.
  EXPECT_EQ(run("mc merge " + a.string() + " " + a.string() + " --out " + m.string()), 2);
  for (const fs::path& d : {a, b, m}) fs::remove_all(d);
}

TEST_F(Campaign, DdsTransportReproducesTheInProcessRow) {
  ASSERT_EQ(rc_, 0);
  const fs::path d = dir("dds");
  fs::remove_all(d);
  // Two cases, all default modes (predictor_corrector included), two launches at a time.
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 2 --jobs 2 --transport dds --no-plots --out " + d.string()), 0);
  const std::vector<std::string> all = lines(slurp(full_ / "cases.csv"));
  const std::vector<std::string> dds = lines(slurp(d / "cases.csv"));
  ASSERT_EQ(dds.size(), 1 + 2 * kModes);
  for (size_t i = 0; i < dds.size(); ++i) EXPECT_EQ(dds[i], all[i]);
  fs::remove_all(d);
}

// The oracle mode: its solves run before the runs in worker processes (the rows do not depend on
// --jobs), its rows carry its note, every mode is paired with it by case, its solve times go to
// preparation.csv and the summary, and the miss-against-oracle figure is drawn.
TEST(CampaignOracle, RowsRatiosPreparationAndFigure) {
  const fs::path two = dir("oracle2"), one = dir("oracle1"), merged = dir("oracle_merged");
  for (const fs::path& d : {two, one, merged}) fs::remove_all(d);
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 2 --modes open_loop,oracle --jobs 2 --out " + two.string()), 0);
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(two / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const gc::CaseRow& r : rows) {
    ASSERT_TRUE(r.completed) << r.message;
    if (r.mode != "oracle") continue;
    EXPECT_EQ(r.message.rfind("oracle: ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find("; target energy reached"), std::string::npos) << r.message;
    EXPECT_LT(r.miss.horizontal_km, 0.1);
    EXPECT_LE(r.chute_q_pa, r.chute_q_limit_pa);
  }
  const nlohmann::json s = nlohmann::json::parse(slurp(two / "summary.json"));
  const auto& o = s.at("ratios_to_oracle").at("open_loop");
  EXPECT_EQ(o.at("paired_cases"), 2);
  EXPECT_GT(o.at("miss_ratio").at("p50").get<double>(), 1.0);
  EXPECT_GT(o.at("excess_km").at("mean").get<double>(), 0.0);
  EXPECT_EQ(s.at("preparation").at("oracle").at("cases"), 2);
  EXPECT_GT(s.at("preparation").at("wall_s").get<double>(), 0.0);
  const std::vector<gc::PreparationTime> prep =
      gc::parse_preparation_csv(slurp(two / "preparation.csv"), "preparation.csv");
  ASSERT_EQ(prep.size(), 2u);
  EXPECT_EQ(prep[1].index, 1u);
  EXPECT_EQ(prep[1].mode, "oracle");
  EXPECT_GT(prep[1].wall_s, 0.0);
  EXPECT_EQ(slurp(two / "miss_vs_oracle.png").substr(0, 4), "\x89PNG");
  // Shards run in the calling process (--jobs 1) give the same rows; merged, their preparations too.
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(run("mc " + base_scenario() + " --cases 2 --modes open_loop,oracle --jobs 1 --no-plots --shard " +
                  std::to_string(i) + "/2 --out " + (i ? one : merged).string()),
              0);
  const fs::path m = dir("oracle_m");
  fs::remove_all(m);
  ASSERT_EQ(run("mc merge " + one.string() + " " + merged.string() + " --out " + m.string()), 0);
  EXPECT_EQ(slurp(m / "cases.csv"), slurp(two / "cases.csv"));
  EXPECT_EQ(gc::parse_preparation_csv(slurp(m / "preparation.csv"), "preparation.csv").size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(slurp(m / "summary.json")).at("preparation").at("oracle").at("cases"), 2);
  for (const fs::path& d : {two, one, merged, m}) fs::remove_all(d);
}

TEST(CampaignFailure, AFailingCaseIsReportedAndTheRestComplete) {
  const fs::path d = dir("failing");
  fs::remove_all(d);
  gc::McOptions o;
  o.scenario_path = base_scenario();
  o.cases = 2;
  o.jobs = 2;
  o.modes = "fixed_reference";
  o.out_dir = d.string();
  o.case_hook = [](uint64_t k, const std::string&, gnc::scenario::Scenario& s) {
    if (k == 0) s.simulation.rtol = -1.0;  // CVODE refuses it: the run ends failed
  };
  std::ostringstream out, err;
  EXPECT_EQ(gc::run_mc(o, out, err), 1);
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(d / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].completed);
  EXPECT_TRUE(rows[1].completed) << rows[1].message;
  EXPECT_NE(err.str().find("case 0 (fixed_reference, seed " + std::to_string(gc::case_seed(2026, 0)) + ") failed"),
            std::string::npos) << err.str();
  EXPECT_NE(err.str().find("2/2 runs  100 %  elapsed"), std::string::npos) << err.str();  // progress with ETA
  EXPECT_NE(err.str().find("ETA"), std::string::npos) << err.str();
  const nlohmann::json s = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(s.at("modes").at("fixed_reference").at("failed"), 1);
  EXPECT_EQ(s.at("failed_runs").at(0).at("seed"), gc::case_seed(2026, 0));
  fs::remove_all(d);
}

TEST(CampaignCli, BadInputExits2) {
  EXPECT_EQ(run("mc " + base_scenario() + " --modes nonsense --cases 1 --out " + dir("bad").string()), 2);
  EXPECT_EQ(run("mc " + base_scenario() + " --shard 2/2 --cases 1 --out " + dir("bad").string()), 2);
  EXPECT_EQ(run("mc /nonexistent.yaml --cases 1 --out " + dir("bad").string()), 2);
}
