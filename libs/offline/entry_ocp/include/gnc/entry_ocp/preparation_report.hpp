// Readable outputs of Algorithm 2: the catalog's metadata JSON (problem, grid, weights, nominal
// figures, solver statistics), the preparation report (the metadata and the wall times) and PNG plots of the nominal like thesis Figures 6.2-6.4
// (control sigma_dot and bank sigma; states; path constraints against their limits).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gnc/entry_ocp/objective_split.hpp"
#include "gnc/entry_ocp/preparation.hpp"

namespace gnc::entry_ocp {

// Nominal figures used by the report and the tests.
struct NominalFigures {
  double duration_s = 0.0, final_velocity = 0.0, objective = 0.0;
  ObjectiveSplit split;
  double max_heat_flux = 0.0, max_dynamic_pressure = 0.0, max_load_factor = 0.0;  // W/m^2, Pa, -
  double heat_margin = 0.0, pressure_margin = 0.0, load_margin = 0.0;  // 1 - max/limit
};

NominalFigures nominal_figures(const entry::TimeProblem& problem, const Solved& nominal, const Eigen::VectorXd& p0);

// The metadata stored in the catalog: a function of the problem and the preparation's results
// only (no wall time, no worker count), so that one scenario's catalog is the same bytes on every
// preparation (docs/entry_ocp.md).
std::string metadata_json(const entry::TimeProblem& problem, const Eigen::VectorXd& p0, const Preparation& prep,
                          const PrepareOptions& options);
// The report gnc prepare writes beside the catalog (CATALOG.json): the metadata plus "timing_s"
// {nominal, subproblems, total [s of wall time], jobs, subproblem_solve [s, one per sub-problem]}.
std::string report_json(const entry::TimeProblem& problem, const Eigen::VectorXd& p0, const Preparation& prep,
                        const PrepareOptions& options);

// Writes nominal_control.png, nominal_states.png, nominal_path.png into dir; returns the files.
// Throws plot::PlotError (e.g. gnuplot missing).
std::vector<std::filesystem::path> write_nominal_plots(const entry::TimeProblem& problem, const Solved& nominal,
                                                       const Eigen::VectorXd& p0, const std::filesystem::path& dir);

}  // namespace gnc::entry_ocp
