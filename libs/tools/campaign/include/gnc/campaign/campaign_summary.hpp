// summary.json of a campaign (docs/montecarlo.md): cases, wall_s, and per guidance mode the
// statistics (statistics.hpp) of the completed runs' horizontal_km, downrange_km,
// crossrange_km, altitude_km and velocity_mps (terminal velocity error), the counts
// constraint_violations (Table 6.2 limits), chute_q_over_limit (> 550 Pa) and
// chute_q_target_over_limit (the target state itself above 550 Pa), ellipse_km (the sigma
// ellipse of (downrange, crossrange), ellipse.hpp, and the fractions inside 1/2/3 sigma), and the ratios of
// every later mode's miss statistics to the first mode's; the failed runs with their seeds.
#pragma once

#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"

namespace gnc::campaign {

// modes: the mode names in their output order (rows of other modes are an error).
std::string campaign_summary_json(const std::vector<CaseRow>& rows, const std::vector<std::string>& modes, double wall_s);

}  // namespace gnc::campaign
