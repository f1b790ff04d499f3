// Campaign folders (campaign_folder.hpp, row_journal.hpp): the manifest round trip, the first
// difference between two campaigns, rows appended one by one and read back after a kill cut the
// last line short, what a resumed command keeps, and the missing runs of a plan.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "gnc/campaign/campaign_folder.hpp"
#include "gnc/campaign/row_journal.hpp"
#include "gnc/campaign/runner.hpp"

namespace fs = std::filesystem;
namespace gc = gnc::campaign;

namespace {

fs::path dir(const std::string& name) {
  return fs::temp_directory_path() / ("gnc_campaign_folder_test_" + std::to_string(::getpid()) + "_" + name);
}

const char* const kScenario = "name: s\nseed: 2026\natmosphere:\n  blend: 0\n  density_sine:\n    amplitude_entry: 0.1\n";

gc::CampaignManifest manifest() {
  gc::CampaignManifest m;
  m.identity = gc::make_identity(kScenario, 2026, {"two_dof", "open_loop"});
  m.plan.cases = 6;
  return m;
}

gc::CaseRow row(uint64_t k, const std::string& mode, bool completed) {
  gc::CaseRow r;
  r.index = k;
  r.mode = mode;
  r.seed = gc::case_seed(2026, k);
  r.dispersion = gc::draw_dispersion(r.seed);
  r.completed = completed;
  r.miss.horizontal_km = 1.0 / 3.0 + static_cast<double>(k);
  r.message = completed ? "target energy reached" : "timeout: no result within 2 s (--run-timeout); the run was ended";
  return r;
}

gc::History history(uint64_t k, const std::string& mode) {
  gc::History h;
  h.index = k;
  h.mode = mode;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < gc::kHistoryColumns; ++c) h.columns[c].push_back(0.125 * i + c);
  return h;
}

void write_manifest(const fs::path& d, const gc::CampaignManifest& m) {
  fs::create_directories(d);
  gc::replace_file((d / gc::kManifestFile).string(), gc::manifest_json(m));
}

}  // namespace

TEST(CampaignManifest, RoundTripsThroughItsFile) {
  gc::CampaignManifest m = manifest();
  m.plan.shard = 2;
  m.plan.shards = 8;
  const gc::CampaignManifest back = gc::parse_manifest(gc::manifest_json(m), "campaign.json");
  EXPECT_EQ(gc::first_difference(back.identity, m.identity), "");
  EXPECT_EQ(back.plan.cases, 6u);
  EXPECT_EQ(back.plan.shard, 2u);
  EXPECT_EQ(back.plan.shards, 8u);
  EXPECT_FALSE(back.plan.only_case);
  EXPECT_EQ(back.plan.text(), "--cases 6 --shard 2/8");
  m.plan = {};
  m.plan.only_case = 4;
  EXPECT_EQ(gc::parse_manifest(gc::manifest_json(m), "campaign.json").plan.text(), "--case 4");
  EXPECT_THROW(gc::parse_manifest("{}", "campaign.json"), std::invalid_argument);
  try {
    gc::parse_manifest("{\"format\": \"something else\"}", "x/campaign.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x/campaign.json: format"), std::string::npos) << e.what();
  }
}

TEST(CampaignManifest, NamesTheFirstDifference) {
  const gc::CampaignIdentity a = manifest().identity;
  gc::CampaignIdentity b = a;
  b.seed = 7;
  EXPECT_EQ(gc::first_difference(a, b), "seed: 2026 in the folder, 7 here");
  b = a;
  b.modes = {"open_loop"};
  EXPECT_EQ(gc::first_difference(a, b), "modes: two_dof,open_loop in the folder, open_loop here");
  b = a;
  b.version = "9.9.9";
  EXPECT_EQ(gc::first_difference(a, b), "version: " + a.version + " in the folder, 9.9.9 here");
  b = a;
  b.columns = "case,mode,seed,state";
  EXPECT_EQ(gc::first_difference(a, b), "cases.csv columns: column 4 is status in the folder, state in this version");
  b = a;
  b.scenario = "name: s\nseed: 2026\natmosphere:\n  blend: 0\n  density_sine:\n    amplitude_entry: 0.2\n";
  EXPECT_EQ(gc::first_difference(a, b), "scenario: atmosphere.density_sine.amplitude_entry is 0.1 in the folder, 0.2 here");
  b.scenario = std::string(kScenario) + "wind:\n";
  EXPECT_EQ(gc::first_difference(a, b), "scenario: line 7 'wind:' only here");
  // Version first: it explains the rest.
  b.version = "9.9.9";
  b.seed = 7;
  EXPECT_EQ(gc::first_difference(a, b).rfind("version:", 0), 0u);
}

TEST(CampaignPlan, ListsAndContainsItsCases) {
  gc::CampaignPlan p;
  p.cases = 10;
  p.shard = 1;
  p.shards = 4;
  EXPECT_EQ(p.case_list(), (std::vector<uint64_t>{1, 5, 9}));
  EXPECT_TRUE(p.contains(5));
  EXPECT_FALSE(p.contains(6));
  EXPECT_FALSE(p.contains(13));
  p.only_case = 6;
  EXPECT_EQ(p.case_list(), (std::vector<uint64_t>{6}));
  EXPECT_TRUE(p.contains(6));
  EXPECT_FALSE(p.contains(5));
}

// Rows written one at a time; a kill in the middle of a row leaves a line without newline, which
// is not read, and a history without its row, which is dropped.
TEST(RowJournal, AKilledWriterLeavesEveryFinishedRowReadable) {
  const fs::path d = dir("journal");
  fs::remove_all(d);
  {
    gc::RowJournal j(d.string(), {row(0, "two_dof", true)}, {history(0, "two_dof")});
    const gc::History h = history(1, "two_dof");
    j.append(row(1, "two_dof", true), &h);
    j.append(row(0, "open_loop", false), nullptr);
  }
  gc::CampaignFolder f = gc::read_campaign_folder(d.string());
  ASSERT_EQ(f.rows.size(), 3u);
  EXPECT_EQ(f.torn_lines, 0);
  EXPECT_EQ(gc::csv_row(f.rows[1]), gc::csv_row(row(1, "two_dof", true)));  // 17 digits: the same doubles
  EXPECT_FALSE(f.rows[2].completed);
  ASSERT_EQ(f.histories.size(), 2u);
  EXPECT_EQ(gc::histories_csv(f.histories), gc::histories_csv({history(0, "two_dof"), history(1, "two_dof")}));
  // The kill: half of the next history and half of a row.
  const std::string next_history = gc::histories_csv({history(2, "two_dof")});
  std::ofstream(d / "histories.csv", std::ios::app) << next_history.substr(next_history.find('\n') + 1, 40);
  const std::string next_row = gc::csv_row(row(2, "two_dof", true));
  std::ofstream(d / "cases.csv", std::ios::app) << next_row.substr(0, next_row.size() / 2);
  f = gc::read_campaign_folder(d.string());
  EXPECT_EQ(f.rows.size(), 3u);
  EXPECT_EQ(f.torn_lines, 1);
  EXPECT_EQ(f.histories.size(), 2u);
  fs::remove_all(d);
}

TEST(ResumeFolder, KeepsCompletedRunsAndFliesTheRest) {
  const fs::path d = dir("resume");
  fs::remove_all(d);
  const gc::CampaignManifest m = manifest();
  write_manifest(d, m);
  {
    gc::RowJournal j(d.string(), {}, {});
    const gc::History h0 = history(0, "two_dof");
    j.append(row(0, "two_dof", true), &h0);
    j.append(row(0, "open_loop", false), nullptr);  // failed: flown again
    j.append(row(1, "two_dof", true), nullptr);     // no history although case 1 < 2: flown again
    j.append(row(3, "open_loop", true), nullptr);   // case 3 >= 2 keeps no history
  }
  gc::Resume r = gc::resume_folder(d.string(), m, 2);
  ASSERT_EQ(r.kept.size(), 2u);
  EXPECT_EQ(r.kept[0].index, 0u);
  EXPECT_EQ(r.kept[1].index, 3u);
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.no_history, 1u);
  ASSERT_EQ(r.kept_histories.size(), 1u);
  // Without histories asked for, case 1 is done and case 0's history is not kept.
  r = gc::resume_folder(d.string(), m, 0);
  EXPECT_EQ(r.kept.size(), 3u);
  EXPECT_TRUE(r.kept_histories.empty());
  // The missing runs of the plan, named.
  const std::vector<gc::RunKey> missing = gc::missing_runs(m.plan, m.identity.modes, gc::read_campaign_folder(d.string()).rows);
  EXPECT_EQ(missing.size(), 12u - 4u);
  EXPECT_EQ(gc::runs_text(missing), "cases 1 (open_loop), 2, 3 (two_dof), 4, 5");
  EXPECT_EQ(gc::runs_text(missing, 2), "cases 1 (open_loop), 2 and 3 more");
  fs::remove_all(d);
}

TEST(ResumeFolder, RefusesAnotherCampaignNamingTheDifference) {
  const fs::path d = dir("refuse");
  fs::remove_all(d);
  gc::CampaignManifest m = manifest();
  write_manifest(d, m);
  { gc::RowJournal j(d.string(), {row(4, "two_dof", true)}, {}); }
  auto message = [&](const gc::CampaignManifest& here) {
    try {
      gc::resume_folder(d.string(), here, 0);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  gc::CampaignManifest other = m;
  other.identity.seed = 9;
  EXPECT_EQ(message(other), d.string() + ": holds another campaign (seed: 2026 in the folder, 9 here): choose another --out");
  other = m;
  other.plan.cases = 4;  // case 4 is not in --cases 4
  EXPECT_EQ(message(other), d.string() + ": holds case 4 (two_dof), which --cases 4 does not run: choose another --out");
  other.plan.cases = 100;  // a larger campaign of the same cases keeps the folder's runs
  EXPECT_EQ(message(other), "accepted");
  // A cases.csv without campaign.json is not taken for a campaign of this version.
  fs::remove(d / gc::kManifestFile);
  EXPECT_NE(message(m).find("holds a cases.csv but no campaign.json"), std::string::npos) << message(m);
  fs::remove_all(d);
  EXPECT_EQ(message(m), "accepted");  // a new folder
  EXPECT_TRUE(gc::resume_folder(d.string(), m, 0).kept.empty());
}

TEST(FolderLock, ASecondWriterOfTheSameFolderIsRefused) {
  const fs::path d = dir("lock");
  fs::remove_all(d);
  {
    const gc::FolderLock first(d.string());  // creates the folder
    EXPECT_TRUE(fs::is_directory(d));
    try {
      const gc::FolderLock second(d.string());
      FAIL() << "a second lock was granted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), d.string() + ": another gnc mc is writing this folder");
    }
    EXPECT_TRUE(fs::is_empty(d));  // nothing written into the folder
  }
  EXPECT_NO_THROW(gc::FolderLock again(d.string()));  // released with the first
  fs::remove_all(d);
}
