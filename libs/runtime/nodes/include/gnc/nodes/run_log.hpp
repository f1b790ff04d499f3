// The run's record, kept by the environment node: one row per tick (truth, navigation,
// command), the peaks of the path-constraint quantities, and the terminal state; written as
// trajectory.csv (10 Hz) and the core of summary.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"
#include "gnc/guidance/miss_distance.hpp"
#include "gnc/nodes/update_stats.hpp"

namespace gnc::nodes {

struct LogRow {
  msg::TruthState truth;
  msg::NavEstimate nav;
  msg::BankCommand command;
};

struct Peaks {
  double heat_flux_kw_m2 = 0.0;
  double dynamic_pressure_kpa = 0.0;
  double load_factor_g = 0.0;
};

struct RunSummary {
  std::string scenario;
  msg::RunResult result;
  guidance::Miss miss;
  Peaks peaks;
  uint32_t ticks = 0;
  int32_t reversals = 0;
  uint32_t references = 0;         // published by the trajectory-update node (valid or not)
  uint32_t references_flown = 0;   // distinct references the tracker used (BankCommand.ref_seq)
  UpdateStats updates;             // sensitivity updates by Theta outcome, tau of the nearest reference
  double wall_s = 0.0;  // not part of the deterministic output
};

class RunLog {
 public:
  void add(const LogRow& row);
  const std::vector<LogRow>& rows() const { return rows_; }
  Peaks peaks() const { return peaks_; }

  // CSV text: the truth columns of the issue, then nav_ columns, then diagnostics.
  std::string csv() const;

 private:
  std::vector<LogRow> rows_;
  Peaks peaks_;
};

// summary.json text (without transport and nodes: the launcher adds them).
std::string summary_json(const RunSummary& s);
// The inverse, for the fields summary_json writes (throws on malformed text).
RunSummary parse_summary_json(const std::string& text);

}  // namespace gnc::nodes
