// The sensitivity catalog a scenario uses (guidance.trajectory_update.catalog, docs/two_dof.md):
// a named file, or `auto`: prepared on first use by Algorithm 2 (entry_ocp::prepare on the
// scenario's entry problem, entry_problem_factory.hpp, with the default PrepareOptions) and
// cached as <cache>/catalog-<key>.gnccat, where
//   <cache> = $GNC_CACHE_DIR, else $XDG_CACHE_HOME/gnc, else $HOME/.cache/gnc, and
//   <key>   = 16 hex digits of a 64-bit FNV-1a hash of everything the catalog depends on: a
//             format tag, the nominal parameter p0 (unperturbed entry and target), the target
//             velocity, the vehicle, the atmosphere and aerodynamic tables (builtin, or the
//             bytes of the file), and the preparation options (grid, passes, references).
// The perturbations, noise, wind, seed and guidance keys do not enter: one catalog serves every
// case of a campaign. Concurrent preparations of one key (several launches, the node processes
// of one launch) are serialised by an exclusive lock on <cache>/catalog-<key>.lock; the file is
// written atomically (feedback_law::write_catalog_file).
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

std::filesystem::path catalog_cache_dir();
std::string catalog_cache_key(const scenario::Scenario& s);

// The catalog file of the scenario: its named file, or for `auto` the cache file, prepared first
// if missing (progress lines of the preparation go to `progress`, may be null). Throws
// std::runtime_error naming the key and the file when it cannot be prepared or read.
std::filesystem::path resolve_catalog(const scenario::Scenario& s, std::ostream* progress = nullptr);

// resolve_catalog and read the file (feedback_law::read_catalog_file; a corrupt or truncated
// file is an error naming it). The decoded catalog is shared, read only, by every run of the
// process that uses the same file (same path, size and modification time): the runs of an
// in-process Monte Carlo campaign decode it once instead of once per run. The process keeps the
// last file read.
std::shared_ptr<const feedback_law::Catalog> load_catalog(const scenario::Scenario& s, std::ostream* progress = nullptr);

}  // namespace gnc::nodes
