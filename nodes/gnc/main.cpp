// gnc: the project's one command-line entry point. Each subcommand lives in a cmd_*.cpp file
// of this folder and registers itself (registry.hpp, in this folder).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <vector>

#include "registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Mars entry GNC simulation: launch scenarios, prepare catalogs, run campaigns"};
  app.require_subcommand(1);
  int rc = 0;
  std::vector<gnc::cli::Command> commands = gnc::cli::commands();  // static-init order varies
  std::sort(commands.begin(), commands.end(),
            [](const gnc::cli::Command& a, const gnc::cli::Command& b) { return a.name < b.name; });
  for (const gnc::cli::Command& c : commands) c.add(app, rc);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return rc;
}
