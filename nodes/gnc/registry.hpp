// Self-registration of gnc subcommands: a cmd_*.cpp file defines
//   static gnc::cli::Registrar reg{"name", [](CLI::App& app, int& rc) { ... }};
// where the callback adds its subcommand to `app` and, from the subcommand's callback, stores
// the exit code in `rc` (0 success, 1 run failure, 2 bad input).
// Commands that share a parent (`gnc bench launch`, `gnc bench guidance`, ...) get the parent
// through group(app, "bench", ...), which creates it on first use.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace gnc::cli {

struct Command {
  std::string name;
  std::function<void(CLI::App&, int&)> add;
};

inline std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

struct Registrar {
  Registrar(std::string name, std::function<void(CLI::App&, int&)> add) {
    commands().push_back({std::move(name), std::move(add)});
  }
};

// The subcommand NAME of APP, created (requiring one subcommand of its own) if it is missing.
inline CLI::App* group(CLI::App& app, const std::string& name, const std::string& description) {
  for (CLI::App* s : app.get_subcommands([&](const CLI::App* c) { return c->get_name() == name; }))
    return s;
  CLI::App* g = app.add_subcommand(name, description);
  g->require_subcommand(1);
  return g;
}

}  // namespace gnc::cli
