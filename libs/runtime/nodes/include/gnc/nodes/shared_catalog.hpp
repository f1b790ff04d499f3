// The prepared sensitivity catalog a node reads: the file the scenario names
// (guidance.trajectory_update.catalog). `auto` is resolved before the nodes start (the launcher
// or gnc prepare; catalog_cache/catalog_cache.hpp in libs/offline): a node process never
// prepares a catalog and links none of the optimal-control code. The launcher (and gnc mc,
// replay, record) checks the file once, before any node starts (check_catalog).
#pragma once

#include <filesystem>
#include <memory>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/scenario/load.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

inline constexpr const char* kCatalogKey = "guidance.trajectory_update.catalog";

// The scenario's catalog file. Throws std::runtime_error naming the key when it is still `auto`.
std::filesystem::path prepared_catalog(const scenario::Scenario& s);

// Reads prepared_catalog(s) (feedback_law::read_catalog_file; a corrupt or truncated file is an
// error naming the key and the file). The decoded catalog is shared, read only, by every run of
// the process that uses the same file (same path, size and modification time): the runs of an
// in-process Monte Carlo campaign decode it once instead of once per run. The process keeps the
// last file read.
std::shared_ptr<const feedback_law::Catalog> load_catalog(const scenario::Scenario& s);

// Empty if the (decoded, valid) catalog was prepared for the scenario's problem: parameter
// count, layout, and the nominal parameters of the scenario (entry and target keys); else what
// does not fit.
std::string catalog_mismatch(const feedback_law::Catalog& catalog, const scenario::Scenario& s);

// Empty if the scenario's catalog file reads (load_catalog: a regular file within the size
// limit, CRC, sizes, tau increasing, every number finite) and fits (catalog_mismatch); else
// why, naming the file.
std::string catalog_problem(const scenario::Scenario& s);

// The scenario error at kCatalogKey, where the scenario gave it (file:line:column: key:
// message); a leading "guidance.trajectory_update.catalog: " of the message is not repeated.
scenario::ScenarioError catalog_error(const scenario::KeyPlaces& places, const std::string& message);

// Throws catalog_error unless catalog_problem(s) is empty.
void check_catalog(const scenario::Scenario& s, const scenario::KeyPlaces& places);

}  // namespace gnc::nodes
