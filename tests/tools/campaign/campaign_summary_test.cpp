// summary.json from hand-made rows: statistics per mode over the completed runs, the counts of
// constraint violations and of chute dynamic pressure over the parachute limit and over 550 Pa,
// the Mach number at opening, ratios, the ratios to the oracle paired by case, and failed runs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gnc/campaign/campaign_summary.hpp"

namespace gc = gnc::campaign;

namespace {
gc::CaseRow row(uint64_t k, const std::string& mode, double horizontal, double q_pa, double peak_q_kpa, bool ok = true,
               double target_q_pa = 500.0) {
  gc::CaseRow r;
  r.index = k;
  r.mode = mode;
  r.seed = 1000 + k;
  r.completed = ok;
  r.miss.horizontal_km = horizontal;
  r.miss.downrange_km = -horizontal;
  r.chute_q_pa = q_pa;
  r.chute_q_target_pa = target_q_pa;
  r.chute_q_limit_pa = 550.0;
  r.chute_mach = 1.5 + 0.1 * static_cast<double>(k);
  r.peaks.dynamic_pressure_kpa = peak_q_kpa;
  r.message = ok ? "target energy reached" : "integration failed";
  return r;
}
}  // namespace

TEST(CampaignSummary, StatisticsCountsAndRatios) {
  const std::vector<gc::CaseRow> rows = {
      row(0, "a", 1.0, 500.0, 10.0), row(0, "b", 2.0, 560.0, 10.0),
      row(1, "a", 3.0, 551.0, 17.5), row(1, "b", 6.0, 400.0, 10.0, true, 600.0),
      row(2, "a", 99.0, 900.0, 30.0, false), row(2, "b", 4.0, 550.0, 16.9)};
  const nlohmann::json j = nlohmann::json::parse(gc::campaign_summary_json(rows, {"a", "b"}, 12.5));
  EXPECT_EQ(j.at("cases"), 3);
  EXPECT_EQ(j.at("wall_s"), 12.5);
  const auto& a = j.at("modes").at("a");
  EXPECT_EQ(a.at("completed"), 2);  // the failed run of case 2 is not in the statistics
  EXPECT_EQ(a.at("failed"), 1);
  EXPECT_DOUBLE_EQ(a.at("horizontal_km").at("mean").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(a.at("horizontal_km").at("std").get<double>(), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(a.at("downrange_km").at("mean").get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(a.at("downrange_km").at("max").get<double>(), 3.0);  // of |x|
  EXPECT_EQ(a.at("constraint_violations"), 1);  // 17.5 kPa > 17
  EXPECT_EQ(a.at("chute_q_over_limit"), 1);     // 551 Pa
  EXPECT_EQ(a.at("chute_q_target_over_limit"), 0);
  const auto& b = j.at("modes").at("b");
  EXPECT_EQ(b.at("completed"), 3);
  EXPECT_EQ(b.at("constraint_violations"), 0);
  EXPECT_EQ(b.at("chute_q_over_limit"), 1);  // 560 Pa; 550 exactly is not over
  EXPECT_EQ(b.at("chute_q_target_over_limit"), 1);  // case 1's target state, 600 Pa
  EXPECT_EQ(b.at("chute_q_over_550"), 1);
  EXPECT_EQ(b.at("chute_q_limit_pa"), 550.0);
  EXPECT_DOUBLE_EQ(b.at("chute_mach").at("p50").get<double>(), 1.6);  // 1.5 1.6 1.7
  EXPECT_DOUBLE_EQ(b.at("chute_mach").at("max").get<double>(), 1.7);
  EXPECT_FALSE(j.contains("ratios_to_oracle"));
  // b: horizontal 2 4 6, p50 4; a: 1 3, p50 2 -> ratio 2; max 6 / 3 = 2.
  const auto& r = j.at("ratios").at("b/a").at("horizontal_km");
  EXPECT_DOUBLE_EQ(r.at("p50").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(r.at("max").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(r.at("std").get<double>(), 2.0 / std::sqrt(2.0));
  ASSERT_EQ(j.at("failed_runs").size(), 1u);
  EXPECT_EQ(j.at("failed_runs").at(0).at("case"), 2);
  EXPECT_EQ(j.at("failed_runs").at(0).at("seed"), 1002);
  EXPECT_THROW(gc::campaign_summary_json(rows, {"a"}, 0.0), std::invalid_argument);
}

// The parachute limit is the row's (the scenario's, 723 Pa by default): 560 Pa is within it but is
// still counted over the thesis's 550 Pa.
TEST(CampaignSummary, ChuteCountsUseTheRowLimitAndReport550Beside) {
  std::vector<gc::CaseRow> rows = {row(0, "a", 1.0, 560.0, 10.0, true, 600.0), row(1, "a", 1.0, 730.0, 10.0)};
  for (gc::CaseRow& r : rows) r.chute_q_limit_pa = 722.9;
  const nlohmann::json a = nlohmann::json::parse(gc::campaign_summary_json(rows, {"a"}, 1.0)).at("modes").at("a");
  EXPECT_EQ(a.at("chute_q_limit_pa"), 722.9);
  EXPECT_EQ(a.at("chute_q_over_limit"), 1);  // 730 Pa
  EXPECT_EQ(a.at("chute_q_target_over_limit"), 0);
  EXPECT_EQ(a.at("chute_q_over_550"), 2);
}

// Ratios to the oracle, paired by case: case 0 oracle 0.02 km (below the 0.1 km resolution, so the
// ratio's denominator is 0.1), case 1 oracle 2 km, case 2 the oracle failed (unpaired).
TEST(CampaignSummary, RatiosToTheOraclePairedByCase) {
  const std::vector<gc::CaseRow> rows = {
      row(0, "b", 1.0, 500.0, 10.0), row(0, "oracle", 0.02, 500.0, 10.0),
      row(1, "b", 3.0, 500.0, 10.0), row(1, "oracle", 2.0, 500.0, 10.0),
      row(2, "b", 50.0, 500.0, 10.0), row(2, "oracle", 0.0, 500.0, 10.0, false),
      row(3, "b", 0.5, 500.0, 10.0), row(3, "oracle", 1.0, 500.0, 10.0)};
  const nlohmann::json j = nlohmann::json::parse(gc::campaign_summary_json(rows, {"b", "oracle"}, 1.0));
  ASSERT_TRUE(j.contains("ratios_to_oracle"));
  const auto& o = j.at("ratios_to_oracle").at("b");
  EXPECT_FALSE(j.at("ratios_to_oracle").contains("oracle"));
  EXPECT_EQ(o.at("paired_cases"), 3);
  // ratios 1 / 0.1 = 10, 3 / 2 = 1.5, 0.5 / 1 = 0.5: median 1.5
  EXPECT_DOUBLE_EQ(o.at("miss_ratio").at("p50").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(o.at("miss_ratio").at("max").get<double>(), 10.0);
  // excess 0.98, 1, -0.5
  EXPECT_DOUBLE_EQ(o.at("excess_km").at("mean").get<double>(), (0.98 + 1.0 - 0.5) / 3.0);
  EXPECT_EQ(o.at("better_than_oracle"), 1);  // case 3, by 0.5 km
  // statistics over the same cases: max 3 / 2
  EXPECT_DOUBLE_EQ(o.at("statistic_ratio").at("max").get<double>(), 1.5);
}

TEST(CampaignSummary, CsvRowRoundTripAndBadInput) {
  gc::CaseRow r = row(7, "open_loop", 1.0 / 3.0, 512.25, 9.0);
  r.message = "say \"hi\", twice";
  r.dispersion.wind_sine.phase_deg = -0.1;
  r.ticks = 2334;
  r.reversals = -1;
  r.updates_accepted = 5;
  r.updates_rejected = 19;
  r.tau_last_accepted = 0.3125;
  r.chute_q_limit_pa = 722.87;
  r.chute_mach = 2.0 / 3.0;
  const std::string text = gc::csv_header() + gc::csv_row(r);
  const std::vector<gc::CaseRow> back = gc::parse_cases_csv(text, "x.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].miss.horizontal_km, 1.0 / 3.0);
  EXPECT_EQ(back[0].dispersion.wind_sine.phase_deg, -0.1);
  EXPECT_EQ(back[0].message, r.message);
  EXPECT_EQ(back[0].reversals, -1);
  EXPECT_EQ(back[0].updates_accepted, 5u);
  EXPECT_EQ(back[0].updates_rejected, 19u);
  EXPECT_EQ(back[0].tau_last_accepted, 0.3125);
  EXPECT_EQ(back[0].chute_q_limit_pa, 722.87);
  EXPECT_EQ(back[0].chute_mach, 2.0 / 3.0);
  EXPECT_EQ(gc::csv_header() + gc::csv_row(back[0]), text);
  try {
    gc::parse_cases_csv(gc::csv_header() + "1,a,2,completed,3,\"m\"\n", "x.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv:2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(gc::parse_cases_csv("nope\n", "x.csv"), std::invalid_argument);
  // A header of another version names the first column that differs.
  std::string old_header = gc::csv_header();
  old_header.replace(old_header.find("wind_amplitude_entry_mps"), 24, "wind_north_mps");
  try {
    gc::parse_cases_csv(old_header, "old.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("old.csv:1: not a cases.csv header of this version: column 23 is "
                                         "'wind_north_mps', expected 'wind_amplitude_entry_mps'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(std::string(gc::csv_header()).find(",chute_q_pa,chute_q_target_pa,chute_q_limit_pa,chute_mach,"),
            std::string::npos);
}
