// PNG figures of a campaign (thesis Figures 6.16-6.20), one panel per guidance mode side by side
// (libs/tools/plot, gnuplot-nox):
// - footprint.png: terminal points, crossrange (x, > 0 right of the approach) against downrange
//   (y, > 0 overshoot), with the 5, 10 and 15 km circles and the terminal velocity directions;
// - ellipses.png: the 1, 2 and 3 sigma ellipses (ellipse.hpp) of (crossrange, downrange) and of
//   (downrange, altitude error), with the points and the velocity directions;
// - miss_cdf.png: empirical distribution of the horizontal miss, every mode in one panel;
// - peaks.png: per case, peak heat flux, peak dynamic pressure, peak load factor and chute
//   dynamic pressure against their limits (Table 6.2, 550 Pa);
// - miss_vs_oracle.png (when the oracle mode ran): each mode's miss against the oracle's, case by
//   case, with the line of equal miss;
// - with histories: states_MODE.png (altitude, longitude, latitude, velocity, flight-path angle,
//   heading, bank against time, and the ground track) and path_constraints_MODE.png (heat flux,
//   dynamic pressure, load factor against time, with the limits).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gnc/campaign/case_row.hpp"
#include "gnc/campaign/history.hpp"

namespace gnc::campaign {

// Writes the figures into DIR (created) and returns their paths. Only completed rows are drawn.
// Throws plot::PlotError (gnuplot missing or failing) naming the file.
std::vector<std::filesystem::path> write_campaign_plots(const std::filesystem::path& dir,
                                                        const std::vector<CaseRow>& rows,
                                                        const std::vector<std::string>& modes,
                                                        const std::vector<History>& histories);

}  // namespace gnc::campaign
