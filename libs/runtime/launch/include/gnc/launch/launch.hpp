// `gnc launch SCENARIO.yaml [--out DIR] [--in-process] [--record FILE.mcap]`: validate the scenario before anything
// starts, run it (four processes over Fast DDS, or in process), write DIR/summary.json and
// DIR/trajectory.csv, print the result table. Exit codes: 0 completed run, 1 failed run,
// 2 bad input (docs/scenario.md, "Input files"; an output folder gnc did not write: "Output folder").
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "gnc/scenario/scenario.hpp"

namespace gnc::launch {

// The prepared catalog file of a scenario whose catalog is `auto` (catalog_cache::
// resolve_catalog_file, libs/offline: it may prepare and cache it first); throws
// std::runtime_error naming the key when it cannot. The launcher calls it before any node
// starts and hands the file to every node process (--catalog), so that no node links the
// catalog preparation.
using CatalogResolver = std::function<std::string(const scenario::Scenario&)>;

struct LaunchOptions {
  std::string scenario_path;
  std::string out_dir;  // empty: the scenario's output.dir
  bool in_process = false;
  std::string bin_dir;  // where the node executables are (default: $GNC_BIN_DIR, else beside gnc)
  // Record every message of the run to this MCAP file; empty: the scenario's output.record
  // (relative to the output folder), and no recording when that is empty too.
  std::string record_path;
  // Empty: a scenario whose catalog is `auto` is refused as bad input (exit 2).
  CatalogResolver resolve_catalog;
  // Roles played by the user's own processes (--external), added to guidance.external: not
  // started; the launcher prints what such a process needs to join (print_external).
  std::vector<std::string> external;
};

int launch(const LaunchOptions& o, std::ostream& out, std::ostream& err);

}  // namespace gnc::launch
