// The prepared sensitivity catalog a node reads: the file the scenario names
// (guidance.trajectory_update.catalog). `auto` is resolved before the nodes start (the launcher
// or gnc prepare; catalog_cache/catalog_cache.hpp in libs/offline): a node process never
// prepares a catalog and links none of the optimal-control code.
#pragma once

#include <filesystem>
#include <memory>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

// The scenario's catalog file. Throws std::runtime_error naming the key when it is still `auto`.
std::filesystem::path prepared_catalog(const scenario::Scenario& s);

// Reads prepared_catalog(s) (feedback_law::read_catalog_file; a corrupt or truncated file is an
// error naming the key and the file). The decoded catalog is shared, read only, by every run of
// the process that uses the same file (same path, size and modification time): the runs of an
// in-process Monte Carlo campaign decode it once instead of once per run. The process keeps the
// last file read.
std::shared_ptr<const feedback_law::Catalog> load_catalog(const scenario::Scenario& s);

}  // namespace gnc::nodes
