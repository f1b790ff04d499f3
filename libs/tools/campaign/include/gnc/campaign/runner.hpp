// Runs the cases of a campaign: case k (seed_k = derive_seed(campaign seed, k)) is the base
// scenario with draw_dispersion(seed_k) applied, flown once per guidance mode. The (case, mode)
// runs are independent and deterministic; `jobs` threads take them in order, each flying its runs
// in a worker process of its own (run_worker.hpp: a crash or a hung run costs that run only), and
// the rows are stored by (case, mode) index, so the output never depends on scheduling.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"
#include "gnc/campaign/guidance_modes.hpp"
#include "gnc/campaign/history.hpp"
#include "gnc/campaign/run_worker.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

struct CampaignOptions {
  uint64_t seed = 1;                  // campaign seed
  std::vector<uint64_t> cases;        // case numbers to run, in output order
  int jobs = 1;                       // workers (>= 1); dds: concurrent launches
  WorkerSetup worker;                 // the gnc program, transport and node executables
  double run_timeout_s = 0.0;         // per-run wall-clock limit (<= 0: none)
  // Runs already done (a resumed campaign): not flown again, in the output as given. Their
  // histories are kept as given too.
  std::vector<CaseRow> kept;
  std::vector<History> kept_histories;
  // Test hooks: called on each case's scenario after the mode configured it (may modify or
  // throw), and once a run is sent to its worker, with the worker's process id.
  std::function<void(uint64_t case_index, const std::string& mode, scenario::Scenario&)> case_hook;
  std::function<void(uint64_t case_index, const std::string& mode, pid_t worker)> run_started;
  // Called after every finished run, serialised, in the order runs finish: (runs done, runs
  // total, its row, its history or null).
  std::function<void(size_t done, size_t total, const CaseRow& row, const History* history)> finished;
  // State histories are kept for the cases k < histories (every mode), decimated to history_period_s.
  uint64_t histories = 0;
  double history_period_s = 1.0;
  // Where the modes' preparations (GuidanceMode::prepare, e.g. the oracle's solves) report progress.
  std::ostream* preparation_log = nullptr;
};


struct CampaignRuns {
  std::vector<CaseRow> rows;         // one per (case, mode), ordered by the order of o.cases, then of modes
  std::vector<History> histories;    // of the completed runs of cases k < o.histories, in the same order
  size_t flown = 0;                  // runs flown (not kept)
  long worker_peak_rss_kb = 0;       // the largest resident set of any worker
  std::vector<PreparationTime> preparations;  // of the modes with a preparation, by mode then case
  double preparation_wall_s = 0.0;   // the preparations' elapsed time (before the runs)
};

uint64_t case_seed(uint64_t campaign_seed, uint64_t case_index);

// The scenario of case k in the given mode.
scenario::Scenario case_scenario(const scenario::Scenario& base, const GuidanceMode& mode, uint64_t campaign_seed,
                                 uint64_t case_index);

// The final course [rad] of the great circle from the scenario's entry point to its target: the
// downrange axis of guidance::miss_distance.
double approach_course_rad(const scenario::Scenario& s);

// Every (case, mode) run not in o.kept, after the modes' preparations of the cases they fly
// (with o.jobs worker processes; a preparation's note starts its runs' messages). A run that
// throws, does not complete, crashes its worker or exceeds o.run_timeout_s gives a row with
// completed = false and the reason; the rest go on.
CampaignRuns run_campaign(const scenario::Scenario& base, const std::vector<GuidanceMode>& modes,
                                  const CampaignOptions& o);

// The cases of shard i of n (k % n == i) among 0 .. cases-1.
std::vector<uint64_t> shard_cases(uint64_t cases, uint64_t shard, uint64_t shards);

}  // namespace gnc::campaign
