// gnc launch SCENARIO.yaml [--out DIR] [--in-process] [--record FILE.mcap] [--external ROLE]...
#include <CLI/CLI.hpp>

#include <iostream>

#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/launch/launch.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg{"launch", [](CLI::App& app, int& rc) {
  auto opts = std::make_shared<gnc::launch::LaunchOptions>();
  opts->resolve_catalog = gnc::catalog_cache::resolve_catalog_file;  // `auto`: prepared before the nodes start
  CLI::App* c = app.add_subcommand("launch", "Fly a scenario end to end (four processes over Fast DDS, or in process)");
  c->add_option("scenario", opts->scenario_path, "Scenario YAML")->required();
  c->add_option("--out", opts->out_dir, "Output folder (default: the scenario's output.dir)");
  c->add_flag("--in-process", opts->in_process, "Run the node classes in one process over an in-memory bus");
  c->add_option("--record", opts->record_path,
                 "Record every message of the run to this MCAP file (default: the scenario's output.record)");
  c->add_option("--external", opts->external,
                 "A role (drag_tracking, trajectory_update) your own process plays: not started, the run waits for it "
                 "(guidance.external; docs/topics.md, \"Writing your own node\")");
  c->callback([opts, &rc] { rc = gnc::launch::launch(*opts, std::cout, std::cerr); });
}};
}  // namespace
