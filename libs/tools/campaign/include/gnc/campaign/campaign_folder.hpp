// A campaign folder (gnc mc --out DIR) and what makes it resumable (docs/montecarlo.md,
// "Resuming"): DIR/campaign.json names the campaign (program version and cases.csv columns,
// base scenario, campaign seed, guidance modes) and the cases the last command planned (--cases,
// --shard, --case); DIR/cases.csv and DIR/histories.csv grow by one run at a time
// (row_journal.hpp), so a killed campaign leaves every finished run readable.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"
#include "gnc/campaign/history.hpp"

namespace gnc::campaign {

// What must be equal for two folders to hold runs of one campaign.
struct CampaignIdentity {
  std::string version;           // program version (CMake PROJECT_VERSION)
  std::string columns;           // the cases.csv header, without its newline
  std::string scenario;          // the base scenario as loaded (scenario::dump_scenario)
  uint64_t seed = 0;             // campaign seed
  std::vector<std::string> modes;
};

// The cases a command asks for: 0 .. cases-1 with k % shards == shard, or the one case only_case.
struct CampaignPlan {
  uint64_t cases = 0;
  uint64_t shard = 0, shards = 1;
  std::optional<uint64_t> only_case;
  std::vector<uint64_t> case_list() const;
  bool contains(uint64_t k) const;
  std::string text() const;  // "--cases 100 --shard 0/8", "--case 3"
};

struct CampaignManifest {
  CampaignIdentity identity;
  CampaignPlan plan;
};

// This program's version and columns with the given scenario, seed and modes.
CampaignIdentity make_identity(const std::string& scenario_dump, uint64_t seed, const std::vector<std::string>& modes);

std::string manifest_json(const CampaignManifest& m);
// Throws std::invalid_argument naming FILE_NAME for malformed text.
CampaignManifest parse_manifest(const std::string& text, const std::string& file_name);

// Empty when equal; else the first difference, in the order version, columns, seed, modes,
// scenario (the first differing line), e.g. "seed: 2026 in the folder, 7 here".
std::string first_difference(const CampaignIdentity& folder, const CampaignIdentity& here);

inline constexpr const char* kManifestFile = "campaign.json";

// Everything DIR holds: its manifest (none when DIR has no campaign.json) and the runs of its
// cases.csv and histories.csv. A last line cut short (no newline: the campaign was killed while
// writing it) is not read and counted in torn_lines; a history without a row is dropped.
struct CampaignFolder {
  std::optional<CampaignManifest> manifest;
  std::vector<CaseRow> rows;
  std::vector<History> histories;
  int torn_lines = 0;
};
// Throws std::invalid_argument naming the file and line for a malformed file.
CampaignFolder read_campaign_folder(const std::string& dir);

// The runs of PLAN (every case, every mode of the identity) that FOLDER has no row of, as
// (case, mode) in plan order.
struct RunKey {
  uint64_t index = 0;
  std::string mode;
  bool operator<(const RunKey& o) const { return index != o.index ? index < o.index : mode < o.mode; }
  bool operator==(const RunKey& o) const { return index == o.index && mode == o.mode; }
};
std::vector<RunKey> missing_runs(const CampaignPlan& plan, const std::vector<std::string>& modes,
                                 const std::vector<CaseRow>& rows);

// What a command (manifest HERE, keeping the histories of cases k < histories) keeps of the
// folder DIR: its completed runs (with their histories); failed runs, runs whose history is
// missing and a line cut short are flown again. Throws std::invalid_argument, naming the folder
// and the reason, when DIR holds another campaign (the first difference), runs outside HERE's
// plan, or a cases.csv without campaign.json. A folder without cases.csv keeps nothing.
struct Resume {
  std::vector<CaseRow> kept;
  std::vector<History> kept_histories;
  size_t failed = 0;       // failed runs of the folder, flown again
  size_t no_history = 0;   // completed runs flown again for their history
  int torn_lines = 0;
};
Resume resume_folder(const std::string& dir, const CampaignManifest& here, uint64_t histories);

// Exclusive use of a campaign folder while a command writes it (flock on the folder itself, so
// nothing is created in it): a second gnc mc on the same folder is refused instead of writing
// rows twice. Creates the folder when it does not exist. Throws std::invalid_argument.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// "cases 3, 11 (two_dof), 19 and 40 more": the cases of RUNS (a case that misses only some of the
// modes of RUNS with them), at most `show` of them.
std::string runs_text(const std::vector<RunKey>& runs, size_t show = 12);

}  // namespace gnc::campaign
