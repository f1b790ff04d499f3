// gnc example rocket-car [--json] [--grid N]: the rocket-car study of thesis Sections 5.4-5.5
// (nominal control, switching point, sensitivities, Algorithm 1 iterations as in Table 5.1).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "gnc/rocket_car/study.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {

gnc::cli::Registrar reg{"example", [](CLI::App& app, int& rc) {
  CLI::App* ex = app.add_subcommand("example", "Worked examples of the optimal-control engine");
  ex->require_subcommand(1);
  CLI::App* rc_cmd = ex->add_subcommand("rocket-car", "Rocket car (Problem 5.19): solution, sensitivities, Table 5.1");
  static bool json = false;
  static gnc::rocket_car::StudyOptions opts;
  rc_cmd->add_flag("--json", json, "Print the results as JSON");
  rc_cmd->add_option("--grid", opts.grid_points, "Number of equidistant grid points")->check(CLI::Range(3, 2001));
  rc_cmd->callback([&rc]() {
    rc = gnc::cli::run_verb("gnc example rocket-car", [] {
      const gnc::rocket_car::StudyResult r = gnc::rocket_car::run_study(opts);
      std::cout << (json ? gnc::rocket_car::to_json(r) : gnc::rocket_car::to_text(r)) << "\n";
      return gnc::cli::kSuccess;
    });
  });
}};

}  // namespace
