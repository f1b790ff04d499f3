// Self-registration of gnc subcommands: a cmd_*.cpp file defines
//   static gnc::cli::Registrar reg{"name", [](CLI::App& app, int& rc) { ... }};
// where the callback adds its subcommand to `app` and, from the subcommand's callback, stores
// the exit code in `rc` (0 success, 1 run failure, 2 bad input).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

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

}  // namespace gnc::cli
