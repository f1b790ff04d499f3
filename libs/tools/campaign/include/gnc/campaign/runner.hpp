// Runs the cases of a campaign: case k (seed_k = derive_seed(campaign seed, k)) is the base
// scenario with draw_dispersion(seed_k) applied, flown once per guidance mode. The (case, mode)
// runs are independent and deterministic; a pool of worker threads takes them in order and the
// rows are stored by (case, mode) index, so the output never depends on scheduling.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"
#include "gnc/campaign/guidance_modes.hpp"
#include "gnc/campaign/history.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

enum class Transport { InProcess, Dds };

struct CampaignOptions {
  uint64_t seed = 1;                  // campaign seed
  std::vector<uint64_t> cases;        // case numbers to run, in output order
  int jobs = 1;                       // worker threads (>= 1); dds: concurrent launches
  Transport transport = Transport::InProcess;
  std::string bin_dir;                // dds: where the node executables are (empty: beside the program)
  // Test hook: called on each case's scenario after the mode configured it (may modify or throw).
  std::function<void(uint64_t case_index, const std::string& mode, scenario::Scenario&)> case_hook;
  // Progress: called after every finished run, serialised, with (runs done, runs total, its row).
  std::function<void(size_t done, size_t total, const CaseRow& row)> progress;
  // State histories are kept for the cases k < histories (every mode), decimated to history_period_s.
  uint64_t histories = 0;
  double history_period_s = 1.0;
};

struct CampaignRuns {
  std::vector<CaseRow> rows;         // one per (case, mode), ordered by the order of o.cases, then of modes
  std::vector<History> histories;    // of the completed runs of cases k < o.histories, in the same order
};

uint64_t case_seed(uint64_t campaign_seed, uint64_t case_index);

// The scenario of case k in the given mode.
scenario::Scenario case_scenario(const scenario::Scenario& base, const GuidanceMode& mode, uint64_t campaign_seed,
                                 uint64_t case_index);

// The final course [rad] of the great circle from the scenario's entry point to its target: the
// downrange axis of nodes::miss_distance.
double approach_course_rad(const scenario::Scenario& s);

// Every (case, mode) run. A run that throws or does not complete gives a row with
// completed = false and the message; the rest go on.
CampaignRuns run_campaign(const scenario::Scenario& base, const std::vector<GuidanceMode>& modes,
                                  const CampaignOptions& o);

// The cases of shard i of n (k % n == i) among 0 .. cases-1.
std::vector<uint64_t> shard_cases(uint64_t cases, uint64_t shard, uint64_t shards);

}  // namespace gnc::campaign
