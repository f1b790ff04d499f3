// gnc bench launch [SCENARIO] [--repeat N] [--json]
#include <CLI/CLI.hpp>

#include <iostream>

#include "gnc/bench/launch_benchmark.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg{"bench launch", [](CLI::App& app, int& rc) {
  CLI::App* bench = gnc::cli::group(app, "bench", "Print performance figures");
  struct Opts {
    std::string scenario = "scenarios/mpl_nominal.yaml";
    int repeat = 3;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* l = bench->add_subcommand("launch", "Dynamics evaluations per second; wall time in process and distributed with and without DDS-Security");
  l->add_option("scenario", o->scenario, "Scenario YAML (default scenarios/mpl_nominal.yaml)");
  l->add_option("--repeat", o->repeat, "Runs of each kind (median reported)")->check(CLI::Range(1, 100));
  l->add_flag("--json", o->json, "JSON output");
  l->callback([o, &rc] {
    rc = gnc::cli::run_verb("bench launch", [&] {
      const gnc::bench::LaunchBenchmark b = gnc::bench::benchmark_launch(o->scenario, o->repeat);
      std::cout << (o->json ? gnc::bench::to_json(b) : gnc::bench::to_text(b));
      return gnc::cli::kSuccess;
    });
  });
}};
}  // namespace
