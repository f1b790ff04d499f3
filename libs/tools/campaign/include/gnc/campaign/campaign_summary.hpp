// summary.json of a campaign (docs/montecarlo.md): cases, wall_s, and per guidance mode the
// statistics (statistics.hpp) of the completed runs' horizontal_km, downrange_km,
// crossrange_km, altitude_km and velocity_mps (terminal velocity error), the counts
// constraint_violations (Table 6.2 limits), chute_q_over_limit (over the scenario's parachute
// limit chute_q_limit_pa), chute_q_target_over_limit (the target state itself over it) and
// chute_q_over_550 (the thesis's 0.55 kPa), the Mach number at opening (p50, p95, max),
// ellipse_km (the sigma ellipse of (downrange, crossrange), ellipse.hpp, and the fractions inside
// 1/2/3 sigma), the ratios of every later mode's miss statistics to the first mode's and, when
// the oracle mode ran, every mode's miss against the oracle's paired by case; the failed runs
// with their seeds.
#pragma once

#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"

namespace gnc::campaign {

// The campaign mode that knows each case's world exactly (docs/montecarlo.md, "Oracle"), and the
// miss below which its flown result is not resolved (its accuracy on an undispersed case): the
// floor of the denominator of a per-case ratio to it.
inline constexpr const char* kOracleMode = "oracle";
inline constexpr double kOracleResolutionKm = 0.1;

// modes: the mode names in their output order (rows of other modes are an error).
// preparations: the modes' per-case preparation times (the oracle's solves) and their elapsed
// wall time, summarised per mode under "preparation".
std::string campaign_summary_json(const std::vector<CaseRow>& rows, const std::vector<std::string>& modes, double wall_s,
                                  const std::vector<PreparationTime>& preparations = {},
                                  double preparation_wall_s = 0.0);

}  // namespace gnc::campaign
