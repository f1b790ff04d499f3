// gnc analyze theta-scan CATALOG [--scenario YAML] [--out DIR] [--step S]... [--no-offsets] [--iterations K]
//   [--tolerance T] [--contraction R] [--no-contraction] [--no-defect-check] [--fixed-matrix]
//   Theta at every T_dense point p0(tau), at each reference's p0(i) and at small steps off them:
//   outcome, iterations, error history, the constraint or bound that ended the corrector, the
//   active sets of the neighbouring references (docs/feedback_law.md, "Diagnosis").
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/feedback_analysis/theta_scan.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {
gnc::cli::Registrar reg_scan{"analyze theta-scan", [](CLI::App& app, int& rc) {
  CLI::App* analyze = gnc::cli::group(app, "analyze", "Analyses of the feedback law Theta");
  struct Opts {
    std::string catalog, out;
    gnc::feedback_analysis::ProblemContext context;
    gnc::feedback_analysis::ThetaScanOptions scan;
    std::vector<double> steps;
    bool no_offsets = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* c = analyze->add_subcommand(
      "theta-scan", "Theta at every dense_p point, at each reference's p0 and at small steps off them (diagnosis)");
  c->add_option("catalog", o->catalog, "Sensitivity catalog")->required();
  c->add_option("--scenario", o->context.scenario, "Scenario whose on-board model an entry catalog was prepared on");
  c->add_option("--out", o->out, "Folder for theta_scan.csv and theta_scan.txt (default: print only)");
  c->add_option("--step", o->steps, "Relative offsets off the dense points (default 1e-3)");
  c->add_flag("--no-offsets", o->no_offsets, "Only the dense and reference points");
  c->add_option("--tolerance", o->scan.theta.realtime.tolerance, "Corrector tolerance on max |g_a|")->check(CLI::Range(0.0, 1.0));
  c->add_option("--iterations", o->scan.theta.realtime.max_iterations, "Iterates (Taylor step + corrector steps)")
      ->check(CLI::Range(1, 1000));
  c->add_option("--contraction", o->scan.theta.realtime.contraction_factor, "Relaxed contraction factor r of (5.28)")
      ->check(CLI::Range(1e-6, 1.0));
  auto flag_off = [](bool& b) { return [&b](std::int64_t) { b = false; }; };
  c->add_flag_function("--no-contraction", flag_off(o->scan.theta.realtime.check_contraction), "Without criterion (5.28)");
  c->add_flag_function("--no-defect-check", flag_off(o->scan.theta.realtime.check_defects), "Without criterion (5.29)");
  c->add_flag_function("--fixed-matrix", flag_off(o->scan.theta.realtime.broyden), "Corrector (5.17) with dz/dq only (no Broyden updates)");
  c->callback([o, &rc] {
    rc = gnc::cli::run_verb("analyze theta-scan " + o->catalog, [&] {
      const gnc::feedback_law::Catalog cat = gnc::cli::input([&] { return gnc::feedback_law::read_catalog_file(o->catalog); });
      const auto g = gnc::cli::input([&] { return gnc::feedback_analysis::constraints_for(cat, o->context); });
      if (!o->steps.empty()) o->scan.steps = o->steps;
      o->scan.offsets = !o->no_offsets;
      const auto scan = gnc::feedback_analysis::theta_scan(cat, *g, o->scan);
      gnc::feedback_analysis::print_theta_scan(scan, std::cout);
      if (!o->out.empty()) {
        std::filesystem::create_directories(o->out);
        const std::filesystem::path dir(o->out);
        std::ofstream csv(dir / "theta_scan.csv"), txt(dir / "theta_scan.txt");
        gnc::feedback_analysis::write_theta_scan_csv(scan, csv);
        gnc::feedback_analysis::print_theta_scan(scan, txt);
        if (!csv || !txt) throw std::runtime_error("cannot write into " + o->out);
        std::cout << "wrote " << (dir / "theta_scan.csv").string() << "\n";
      }
      return gnc::cli::kSuccess;
    });
  });
}};
}  // namespace
