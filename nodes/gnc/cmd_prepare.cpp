// gnc prepare SCENARIO.yaml --out CATALOG [--jobs N] [--points N] [--arcs N] [--method M]
//              [--refine K] [--references N] [--tnom-end T] [--no-plots] [--no-multipliers]
// Algorithm 2: solves the nominal entry problem (Problem 6.15) of the scenario on the refined
// grid, the sub-problems along it, their sensitivities, and writes the sensitivity catalog
// CATALOG (feedback_law format), CATALOG.json (the report: metadata and wall times) and nominal_*.png next to it
// (docs/entry_ocp.md).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry_ocp/preparation_report.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/scenario/load.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {

struct PrepareCli {
  std::string scenario, out;
  std::string method = "multiple-shooting";
  bool no_plots = false;
  gnc::entry_ocp::PrepareOptions options;
};

// A file that starts as a catalog does ("GNCS"): one gnc prepare may replace.
bool is_catalog(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char magic[4] = {};
  return f.read(magic, 4) && std::string(magic, 4) == "GNCS";
}

int run(const PrepareCli& c) {
  namespace fs = std::filesystem;
  using namespace gnc;
  entry_ocp::PrepareOptions o = c.options;
  const scenario::Scenario s = cli::input([&] {
    scenario::Scenario loaded = scenario::load_scenario(c.scenario);
    o.grid.method = entry_ocp::parse_method(c.method);
    if (fs::exists(fs::symlink_status(c.out)) && !(fs::is_regular_file(c.out) && is_catalog(c.out)))
      throw std::invalid_argument("--out " + c.out + ": exists and is not a catalog; gnc replaces nothing it did not write");
    return loaded;
  });
  // The problem the trajectory-update node flies (one definition: the catalog always matches).
  const entry::TimeProblem pb = nodes::make_entry_problem(s);
  const Eigen::VectorXd p0 = nodes::nominal_entry_parameters(s);
  entry_ocp::Preparation prep = entry_ocp::prepare(pb, p0, o, &std::cerr);
  prep.catalog.metadata = entry_ocp::metadata_json(pb, p0, prep, o);
  const fs::path out(c.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(dir);
  feedback_law::write_catalog_file(out, prep.catalog);
  std::ofstream(out.string() + ".json") << entry_ocp::report_json(pb, p0, prep, o) << "\n";
  std::vector<fs::path> plots;
  if (!c.no_plots) plots = entry_ocp::write_nominal_plots(pb, prep.nominal.solved, p0, dir);
  const entry_ocp::NominalFigures f = entry_ocp::nominal_figures(pb, prep.nominal.solved, p0);
  std::printf("nominal: duration %.2f s, v_f %.2f m/s, objective %.4f (split %.1f/%.1f/%.1f/%.1f %%)\n",
              f.duration_s, f.final_velocity, f.objective, f.split.percent(0), f.split.percent(1),
              f.split.percent(2), f.split.percent(3));
  std::printf("path margins: heat flux %.1f %%, dynamic pressure %.1f %%, load factor %.1f %%\n",
              100 * f.heat_margin, 100 * f.pressure_margin, 100 * f.load_margin);
  std::printf("catalog: %s, %zu bytes, %d references; report %s.json\n", out.c_str(),
              static_cast<size_t>(fs::file_size(out)), prep.catalog.lp(), out.c_str());
  for (const fs::path& p : plots) std::printf("plot: %s\n", p.c_str());
  std::printf("wall time: %.1f s (nominal %.1f s, sub-problems %.1f s, %d jobs)\n", prep.wall_s, prep.nominal_s,
              prep.subproblems_s, o.jobs);
  return cli::kSuccess;
}

gnc::cli::Registrar reg{"prepare", [](CLI::App& app, int& rc) {
  auto c = std::make_shared<PrepareCli>();
  CLI::App* cmd = app.add_subcommand("prepare", "Algorithm 2: nominal entry OCP, sub-problems, sensitivity catalog");
  cmd->add_option("scenario", c->scenario, "Scenario YAML")->required();
  cmd->add_option("--out", c->out, "Catalog file to write (CATALOG.json and nominal_*.png go next to it)")->required();
  cmd->add_option("--jobs", c->options.jobs, "Worker processes for the sub-problems (default 2)")->check(CLI::Range(1, 64));
  cmd->add_option("--points", c->options.grid.points, "Control grid points l_u (default 81)")->check(CLI::Range(5, 2001));
  cmd->add_option("--arcs", c->options.grid.arcs, "Multiple-shooting arcs (default 20)")->check(CLI::Range(1, 2000));
  cmd->add_option("--method", c->method, "multiple-shooting (default), single-shooting or full-discretisation");
  cmd->add_option("--refine", c->options.refine_passes, "Grid refinement passes (default 2)")->check(CLI::Range(0, 10));
  cmd->add_option("--references", c->options.references, "Sub-problems |T_nom| (default 60)")->check(CLI::Range(1, 1000));
  cmd->add_option("--tnom-end", c->options.tnom_end, "Last tau of T_nom (default 0.8)")->check(CLI::Range(0.0, 0.99));
  cmd->add_flag("--no-plots", c->no_plots, "Do not write the PNG plots");
  cmd->add_flag("--no-multipliers", [c](std::int64_t) { c->options.multipliers = false; },
                "Leave the multiplier sensitivities out of the catalog (smaller; no deactivation test online)");
  cmd->callback([c, &rc] { rc = gnc::cli::run_verb("gnc prepare", [&] { return run(*c); }); });
}};

}  // namespace
