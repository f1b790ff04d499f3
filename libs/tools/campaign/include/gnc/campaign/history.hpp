// Per-case state histories for the campaign plots (thesis Figures 6.19 and 6.20): a few columns
// of a run's trajectory.csv (10 Hz), decimated, kept for the first --histories cases only (so the
// memory stays bounded), written as DIR/histories.csv (one row per case, mode and sample).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gnc::campaign {

enum HistoryColumn {
  kTime, kAltitude, kLongitude, kLatitude, kVelocity, kFlightPath, kHeading, kBank, kHeatFlux, kDynamicPressure,
  kLoadFactor, kHistoryColumns
};
// The trajectory.csv names of the columns, in HistoryColumn order (time_s, altitude_m, ...).
const std::array<const char*, kHistoryColumns>& history_column_names();

struct History {
  uint64_t index = 0;  // case
  std::string mode;
  std::array<std::vector<double>, kHistoryColumns> columns;  // same length each
  size_t size() const { return columns[kTime].size(); }
};

// The history columns of TRAJECTORY_CSV (a RunLog::csv text) at the first row, then every row
// whose time reaches the next multiple of PERIOD_S after the first row's time, and the last row.
// Throws std::invalid_argument when a column is missing or a number malformed.
History decimate_trajectory(const std::string& trajectory_csv, double period_s);

// The value of COLUMN (a trajectory.csv name, e.g. heading_deg, mach) in the last row of
// TRAJECTORY_CSV: the terminal state. Throws std::invalid_argument for a missing column.
double terminal_value(const std::string& trajectory_csv, const std::string& column);

std::string histories_csv(const std::vector<History>& h);  // header "case,mode,time_s,..."
// Throws std::invalid_argument naming FILE_NAME and the line for a malformed file.
std::vector<History> parse_histories_csv(const std::string& text, const std::string& file_name);

}  // namespace gnc::campaign
