// `gnc mc` (docs/montecarlo.md):
//   gnc mc SCENARIO [--cases N] [--jobs J] [--out DIR] [--case K] [--modes a,b] [--transport
//          in-process|dds] [--shard I/N] [--seed S]
//   gnc mc merge DIR1 DIR2 ... --out DIR
// write DIR/cases.csv and DIR/summary.json. Exit codes: 0 every run completed, 1 a run failed
// (its row says so, with its seed), 2 bad input.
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
  std::string modes = "fixed_reference,open_loop";
  std::string transport = "in-process";
  std::string shard;  // "I/N" or empty
  std::optional<uint64_t> seed;  // default: the scenario's seed
  std::string bin_dir;
  // Test hook, passed to CampaignOptions::case_hook.
  std::function<void(uint64_t, const std::string&, scenario::Scenario&)> case_hook;
};

int run_mc(const McOptions& o, std::ostream& out, std::ostream& err);
int merge_mc(const std::vector<std::string>& dirs, const std::string& out_dir, std::ostream& out, std::ostream& err);

// cases.csv + summary.json into dir (created).
void write_campaign(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes,
                    double wall_s);

}  // namespace gnc::campaign
