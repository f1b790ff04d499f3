// gnc bench leon2 [CATALOG] [--scenario FILE] [--calls N] [--samples N]: Table 6.6-style LEON2 figures
// (gnc/bench/leon2_benchmark.hpp). Needs qemu-sparc and the guest images (scripts/build.sh --leon2).
#include <CLI/CLI.hpp>

#include <iostream>

#include "gnc/bench/leon2_benchmark.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg{"bench leon2", [](CLI::App& app, int& rc) {
  CLI::App* bench = gnc::cli::group(app, "bench", "Print performance figures");
  struct Opts {
    std::string catalog;
    std::string scenario = "scenarios/mpl_nominal.yaml";
    int calls = 50;
    int samples = 5;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* l = bench->add_subcommand("leon2", "Guidance computations on the LEON2 guest: instructions and estimated 80 MHz time");
  l->add_option("catalog", o->catalog, "Sensitivity catalog (gnc prepare) for the online-update rows");
  l->add_option("--scenario", o->scenario, "Scenario whose tracker and reference are measured");
  l->add_option("--calls", o->calls, "Drag-tracking steps measured")->check(CLI::Range(1, 10000));
  l->add_option("--samples", o->samples, "Theta updates measured (with a catalog)")->check(CLI::Range(1, 1000));
  l->callback([o, &rc] {
    rc = gnc::cli::run_verb("bench leon2", [&] {
      std::cout << gnc::bench::to_text(gnc::bench::benchmark_leon2(o->scenario, o->catalog, o->calls, o->samples));
      return gnc::cli::kSuccess;
    });
  });
}};
}  // namespace
