// gnc bench guidance CATALOG [--json] [--samples N] [--iterations K] [--scenario YAML] [--wall-clock]
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/feedback_analysis/theta_benchmark.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg{"bench guidance", [](CLI::App& app, int& rc) {
  CLI::App* bench = gnc::cli::group(app, "bench", "Print performance figures");
  struct Opts {
    std::string catalog;
    bool json = false;
    gnc::feedback_analysis::ThetaBenchmarkOptions bench;
    gnc::feedback_analysis::ProblemContext context;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* g = bench->add_subcommand(
      "guidance", "Median and p99 time of one Theta update (Algorithm 3): with 15 corrector iterations (Table 6.6 breakdown) and as flown");
  g->add_option("catalog", o->catalog, "Sensitivity catalog (gnc prepare --out)")->required();
  g->add_flag("--json", o->json, "JSON output (update_median_ms, update_p99_ms, breakdown_ms{...}, flown{...})");
  g->add_option("--samples", o->bench.samples, "Updates timed")->check(CLI::Range(1, 1000000));
  g->add_option("--scenario", o->context.scenario, "Scenario whose on-board model an entry catalog was prepared on");
  g->add_flag("--wall-clock", [o](std::int64_t) { o->bench.cpu_time = false; }, "Time with the wall clock instead of the thread CPU time");
  g->add_option("--iterations", o->bench.corrector_iterations, "Corrector iterations per update")->check(CLI::Range(0, 1000));
  g->callback([o, &rc] {
    rc = gnc::cli::run_verb("bench guidance " + o->catalog, [&] {
      const gnc::feedback_law::Catalog c = gnc::cli::input([&] { return gnc::feedback_law::read_catalog_file(o->catalog); });
      const auto constraints = gnc::cli::input([&] { return gnc::feedback_analysis::constraints_for(c, o->context); });
      auto b = gnc::feedback_analysis::benchmark_theta(
          c, *constraints, static_cast<std::size_t>(std::filesystem::file_size(o->catalog)), o->bench);
      b.prepare_wall_time = gnc::feedback_analysis::prepare_wall_time(o->catalog, c);
      std::cout << (o->json ? gnc::feedback_analysis::to_json(b) : gnc::feedback_analysis::to_text(b));
      return gnc::cli::kSuccess;
    });
  });
}};
}  // namespace
