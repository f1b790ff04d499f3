// gnc analyze example-catalog OUT            (the rocket-car catalog, for trying Theta)
// gnc analyze correction-space CATALOG [--out DIR] [--resolve] [--every N] [--scenario YAML]
#include <CLI/CLI.hpp>

#include <iostream>

#include "gnc/feedback_analysis/correction_space.hpp"
#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg_example{"analyze example-catalog", [](CLI::App& app, int& rc) {
  CLI::App* analyze = gnc::cli::group(app, "analyze", "Analyses of the feedback law Theta");
  auto out = std::make_shared<std::string>();
  auto opt = std::make_shared<gnc::feedback_analysis::RocketCarCatalogOptions>();
  CLI::App* e = analyze->add_subcommand("example-catalog", "Write the rocket-car sensitivity catalog (Problem 5.19)");
  e->add_option("out", *out, "Catalog file to write")->required();
  e->add_option("--grid", opt->grid_points, "Grid points")->check(CLI::Range(5, 2000));
  e->add_option("--arcs", opt->arcs, "Shooting arcs")->check(CLI::Range(1, 2000));
  e->add_option("--references", opt->references, "References l_p")->check(CLI::Range(1, 1000));
  e->add_option("--stride", opt->stride, "Grid points between references")->check(CLI::Range(1, 1000));
  e->callback([out, opt, &rc] {
    rc = gnc::cli::run_verb("analyze example-catalog", [&] {
      gnc::feedback_law::write_catalog_file(*out, gnc::feedback_analysis::rocket_car_catalog(*opt));
      std::cout << "wrote " << *out << "\n";
      return gnc::cli::kSuccess;
    });
  });
}};

gnc::cli::Registrar reg_space{"analyze correction-space", [](CLI::App& app, int& rc) {
  CLI::App* analyze = gnc::cli::group(app, "analyze", "Analyses of the feedback law Theta");
  struct Opts {
    std::string catalog, out = "correction_space";
    gnc::feedback_analysis::CorrectionSpaceOptions space;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* c = analyze->add_subcommand(
      "correction-space", "Boundary search (Appendix H, Algorithm 4) along the nominal for the unit directions (6.32): CSV and PNG");
  c->add_option("catalog", o->catalog, "Sensitivity catalog")->required();
  c->add_option("--out", o->out, "Output folder (default correction_space)");
  c->add_option("--scenario", o->space.context.scenario, "Scenario whose on-board model an entry catalog was prepared on");
  c->add_flag("--resolve", o->space.resolve, "Also the feasible-space boundary from NLP re-solves (slow)");
  c->add_option("--every", o->space.every, "Analyse every n-th reference")->check(CLI::Range(1, 100000));
  c->add_option("--accuracy", o->space.boundary.accuracy, "Relative accuracy of the bisection")->check(CLI::Range(1e-6, 1.0));
  c->add_option("--tolerance", o->space.theta.realtime.tolerance, "Corrector tolerance on max |g_a|")->check(CLI::Range(0.0, 1.0));
  c->callback([o, &rc] {
    rc = gnc::cli::run_verb("analyze correction-space " + o->catalog, [&] {
      const gnc::feedback_law::Catalog cat = gnc::cli::input([&] { return gnc::feedback_law::read_catalog_file(o->catalog); });
      const auto g = gnc::cli::input([&] { return gnc::feedback_analysis::constraints_for(cat, o->space.context); });
      const auto space = gnc::feedback_analysis::correction_space(cat, *g, o->space, [](int done, int total) {
        std::cerr << "\rcorrection space: " << done << "/" << total << std::flush;
      });
      std::cerr << "\n";
      for (const auto& f : gnc::feedback_analysis::write_correction_space(space, o->out)) std::cout << "wrote " << f.string() << "\n";
      return gnc::cli::kSuccess;
    });
  });
}};
}  // namespace
