// `gnc mc` (docs/montecarlo.md):
//   gnc mc SCENARIO [--cases N] [--jobs J] [--out DIR] [--case K] [--modes a,b] [--transport
//          in-process|dds] [--shard I/N] [--seed S] [--run-timeout S]
//          [--histories H] [--no-plots] [--scenarios]
//   gnc mc merge DIR1 DIR2 ... --out DIR [--allow-missing]
//   gnc mc status DIR
//   gnc mc plot DIR [--out DIR2]
// write DIR/campaign.json (campaign_folder.hpp), DIR/cases.csv, DIR/summary.json,
// DIR/histories.csv (the first H cases' state histories at 1 Hz), DIR/preparation.csv (the
// oracle's per-case solve times, when it ran) and the PNG figures of
// campaign_plots.hpp (a missing gnuplot is a warning). A DIR holding part of the same campaign is
// resumed: only its missing and failed runs fly. Exit codes: 0 every run completed, 1 a run
// failed (its row says so, with its seed), 2 bad input; status: 3 runs missing.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/campaign/runner.hpp"

namespace gnc::campaign {

struct McOptions {
  std::string scenario_path;
  uint64_t cases = 100;
  int jobs = 0;  // 0: hardware concurrency
  std::string out_dir = "out/mc";
  std::optional<uint64_t> only_case;  // --case K
  std::string modes = "two_dof,fixed_reference,open_loop,predictor_corrector,hybrid";
  std::string transport = "in-process";
  std::string shard;  // "I/N" or empty
  std::optional<uint64_t> seed;  // default: the scenario's seed
  std::string bin_dir;  // the gnc program and the node executables (empty: beside this program)
  double run_timeout_s = 600.0;  // per-run wall-clock limit (<= 0: none)
  uint64_t histories = 20;  // cases k < histories keep their state histories
  bool plots = true;
  // --scenarios: every run's scenario as DIR/scenarios/case_K_MODE.yaml, which `gnc launch`
  // flies to the same row (the scenario the campaign ran, seed and catalog included).
  bool write_scenarios = false;
  // Test hooks, passed to CampaignOptions::case_hook and run_started.
  std::function<void(uint64_t, const std::string&, scenario::Scenario&)> case_hook;
  std::function<void(uint64_t, const std::string&, pid_t)> run_started;
};

int run_mc(const McOptions& o, std::ostream& out, std::ostream& err);
// Refuses (exit 2) folders of different campaigns and, unless allow_missing, an incomplete set:
// a folder that does not exist or runs of the campaign's cases that no folder has, named.
int merge_mc(const std::vector<std::string>& dirs, const std::string& out_dir, std::ostream& out, std::ostream& err,
             bool plots = true, bool allow_missing = false);
// Runs done, failed and missing per mode of DIR's plan. Exit 0 all completed, 1 all present but
// some failed, 3 some missing, 2 not a campaign folder.
int status_mc(const std::string& dir, std::ostream& out, std::ostream& err);
// The figures of DIR/cases.csv (and DIR/histories.csv when present) into out_dir.
int plot_mc(const std::string& dir, const std::string& out_dir, std::ostream& out, std::ostream& err);

// cases.csv + summary.json (+ histories.csv when histories is not empty, + preparation.csv when
// preparations is not empty) into dir (created).
void write_campaign(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes,
                    double wall_s, const std::vector<History>& histories = {},
                    const std::vector<PreparationTime>& preparations = {}, double preparation_wall_s = 0.0);

}  // namespace gnc::campaign
