// gnc mc SCENARIO [--cases N] [--jobs J] [--out DIR] [--case K] [--modes a,b] [--scenarios]
//        [--transport in-process|dds] [--shard I/N] [--seed S] [--run-timeout S] [--histories H]
//        [--no-plots]
// gnc mc merge DIR1 DIR2 ... --out DIR [--allow-missing]
// gnc mc status DIR
// gnc mc plot DIR [--out DIR2]
// gnc mc worker [--transport dds] [--bin-dir DIR]   (hidden: the process a campaign's runs fly in)
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "gnc/campaign/campaign_cli.hpp"
#include "gnc/campaign/guidance_modes.hpp"
#include "gnc/campaign/run_worker.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg{"mc", [](CLI::App& app, int& rc) {
  auto o = std::make_shared<gnc::campaign::McOptions>();
  auto case_k = std::make_shared<uint64_t>(0);
  auto seed = std::make_shared<uint64_t>(0);
  CLI::App* c = app.add_subcommand("mc", "Monte Carlo campaign over the Table 6.4 dispersions (docs/montecarlo.md)");
  c->add_option("scenario", o->scenario_path, "Base scenario YAML (e.g. scenarios/mpl_montecarlo.yaml)");
  c->add_option("--cases", o->cases, "Number of cases (default 100)");
  c->add_option("--jobs", o->jobs, "Parallel runs, each in a worker process (default: hardware concurrency)");
  c->add_option("--out", o->out_dir, "Output folder (default out/mc); a folder of the same campaign is resumed");
  CLI::Option* case_opt = c->add_option("--case", *case_k, "Run case K alone (same seed and row as in the campaign)");
  std::string known;  // the help lists the campaign's own names and default, so it cannot drift
  for (const std::string& n : gnc::campaign::known_mode_names()) known += (known.empty() ? "" : ", ") + n;
  c->add_option("--modes", o->modes, "Guidance modes, comma separated: " + known + " (default " + o->modes + ")");
  c->add_option("--transport", o->transport, "in-process (default) or dds (the distributed nodes)");
  c->add_option("--shard", o->shard, "Run only cases k with k % N == I");
  CLI::Option* seed_opt = c->add_option("--seed", *seed, "Campaign seed (default: the scenario's seed)");
  c->add_option("--run-timeout", o->run_timeout_s,
                 "Wall-clock limit of one run in seconds: a run past it is ended and recorded as failed (default " +
                     CLI::detail::to_string(o->run_timeout_s) + ", 0: none)");
  c->add_option("--histories", o->histories, "Keep the 1 Hz state histories of the first H cases (default 20)");
  CLI::Option* no_plots = c->add_flag("--no-plots", "Do not write the PNG figures");
  c->add_flag("--scenarios", o->write_scenarios,
              "Write every run's scenario to OUT/scenarios/case_K_MODE.yaml (fly one with gnc launch)");
  auto merge_dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>("out/mc");
  auto allow_missing = std::make_shared<bool>(false);
  CLI::App* m = c->add_subcommand("merge", "Merge the cases.csv of shards and recompute summary.json");
  m->add_option("dirs", *merge_dirs, "Shard output folders")->required();
  m->add_option("--out", *merge_out, "Output folder")->required();
  m->add_flag("--allow-missing", *allow_missing,
              "Merge an incomplete set (missing folders or runs); summary.json lists the missing runs");
  m->callback([merge_dirs, merge_out, allow_missing, &rc] {
    rc = gnc::campaign::merge_mc(*merge_dirs, *merge_out, std::cout, std::cerr, true, *allow_missing);
  });
  auto status_dir = std::make_shared<std::string>();
  CLI::App* st = c->add_subcommand("status", "Runs done, failed and missing per mode of a campaign folder "
                                             "(exit 0 complete, 1 some failed, 3 some missing)");
  st->add_option("dir", *status_dir, "Campaign output folder")->required();
  st->callback([status_dir, &rc] { rc = gnc::campaign::status_mc(*status_dir, std::cout, std::cerr); });
  auto worker_transport = std::make_shared<std::string>("in-process");
  auto worker_bin = std::make_shared<std::string>();
  CLI::App* w = c->add_subcommand("worker", "The process a campaign's runs fly in (started by gnc mc)");
  w->group("");  // hidden
  w->add_option("--transport", *worker_transport);
  w->add_option("--bin-dir", *worker_bin);
  w->callback([worker_transport, worker_bin, &rc] {
    rc = gnc::campaign::worker_main(*worker_transport == "dds", *worker_bin);
  });
  auto plot_dir = std::make_shared<std::string>();
  auto plot_out = std::make_shared<std::string>();
  CLI::App* p = c->add_subcommand("plot", "PNG figures from a campaign folder's cases.csv (and histories.csv)");
  p->add_option("dir", *plot_dir, "Campaign output folder")->required();
  p->add_option("--out", *plot_out, "Folder for the figures (default: DIR)");
  p->callback([plot_dir, plot_out, &rc] {
    rc = gnc::campaign::plot_mc(*plot_dir, plot_out->empty() ? *plot_dir : *plot_out, std::cout, std::cerr);
  });
  c->callback([c, m, p, st, w, o, case_k, seed, case_opt, seed_opt, no_plots, &rc] {
    if (m->parsed() || p->parsed() || st->parsed() || w->parsed()) return;
    if (o->scenario_path.empty()) {
      std::cerr << "mc: the base scenario is required\n";
      rc = gnc::cli::kBadInput;
      return;
    }
    if (*case_opt) o->only_case = *case_k;
    if (*seed_opt) o->seed = *seed;
    o->plots = !*no_plots;
    rc = gnc::campaign::run_mc(*o, std::cout, std::cerr);
  });
}};
}  // namespace
