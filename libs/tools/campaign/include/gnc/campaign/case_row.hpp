// One row of cases.csv: a case flown in one guidance mode, its seed and dispersions, and the
// outcome. Numbers are written with 17 significant digits, so parsing a row gives the same
// doubles and writing it again the same text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/campaign/dispersion.hpp"
#include "gnc/nodes/run_log.hpp"

namespace gnc::campaign {

// Table 6.2 path-constraint limits, and the thesis's 0.55 kPa at parachute opening (Table 6.1),
// reported beside the scenario's own parachute limit (chute_q_limit_pa, docs/models.md
// "Parachute limit").
inline constexpr double kHeatFluxLimitKwM2 = 1600.0;
inline constexpr double kDynamicPressureLimitKpa = 17.0;
inline constexpr double kLoadFactorLimitG = 15.0;
inline constexpr double kThesisChuteDynamicPressurePa = 550.0;

struct CaseRow {
  uint64_t index = 0;  // case number k
  std::string mode;
  uint64_t seed = 0;
  bool completed = false;  // false: the run threw or did not complete ("failed")
  Dispersion dispersion;
  guidance::Miss miss;
  double velocity_error_mps = 0.0;  // terminal velocity - target velocity
  // Terminal velocity direction relative to the approach course (the downrange axis of the miss),
  // in (-180, 180] deg, > 0 turned to the right (towards +crossrange).
  double terminal_course_deg = 0.0;
  double time_s = 0.0;
  double chute_q_pa = 0.0;  // dynamic pressure at the terminal point
  double chute_q_target_pa = 0.0;  // the case's dynamic pressure at the target state (target_dynamic_pressure.hpp)
  double chute_q_limit_pa = 0.0;   // the scenario's parachute limit (scenario::max_dynamic_pressure_pa)
  double chute_mach = 0.0;         // Mach number at the terminal point
  nodes::Peaks peaks;
  uint32_t ticks = 0;
  int32_t reversals = 0;
  uint32_t references = 0;        // published by the trajectory-update node (valid or rejected)
  uint32_t references_flown = 0;  // distinct references the tracker flew
  // Sensitivity updates (two_dof) accepted and rejected by Theta, and the normalised time tau of
  // the nearest reference of the last accepted one (-1: none) (summary guidance.updates_*).
  uint32_t updates_accepted = 0;
  uint32_t updates_rejected = 0;
  double tau_last_accepted = -1.0;
  std::string message;  // run end message, or the failure

  bool constraint_violated() const;
  bool chute_q_over_limit() const { return completed && chute_q_pa > chute_q_limit_pa; }
  bool chute_q_target_over_limit() const { return completed && chute_q_target_pa > chute_q_limit_pa; }
  bool chute_q_over_thesis_limit() const { return completed && chute_q_pa > kThesisChuteDynamicPressurePa; }
};

// A mode's preparation of one case (GuidanceMode::prepare, e.g. the oracle's solves): its wall
// time. Not deterministic, so it is written apart from cases.csv, to preparation.csv
// (case,mode,wall_s).
struct PreparationTime {
  uint64_t index = 0;
  std::string mode;
  double wall_s = 0.0;
};

std::string preparation_csv(const std::vector<PreparationTime>& p);  // with the header
// Throws std::invalid_argument naming the line for a malformed file.
std::vector<PreparationTime> parse_preparation_csv(const std::string& text, const std::string& file_name);

// Fills the outcome fields of row from a run summary (target velocity of the scenario flown).
void set_outcome(CaseRow& row, const nodes::RunSummary& s, double target_velocity_mps);

std::string csv_header();          // with the trailing newline
std::string csv_row(const CaseRow& r);  // with the trailing newline
// Throws std::invalid_argument naming the line for a malformed row or header.
std::vector<CaseRow> parse_cases_csv(const std::string& text, const std::string& file_name);

}  // namespace gnc::campaign
