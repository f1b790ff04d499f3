// The sensitivity catalog a scenario uses (guidance.trajectory_update.catalog, docs/two_dof.md):
// a named file, or `auto`: prepared on first use by Algorithm 2 (entry_ocp::prepare on the
// scenario's entry problem, nodes/entry_problem_factory.hpp, with the default PrepareOptions)
// and cached as <cache>/catalog-<key>.gnccat, where
//   <cache> = $GNC_CACHE_DIR, else $XDG_CACHE_HOME/gnc, else $HOME/.cache/gnc, and
//   <key>   = 16 hex digits of a 64-bit FNV-1a hash of everything the catalog depends on: a
//             format tag, the nominal parameter p0 (unperturbed entry and target), the target
//             velocity, the vehicle, the atmosphere and aerodynamic tables (builtin, or the
//             bytes of the file), the planet model (guidance.trajectory_update.catalog_planet,
//             added only when not the default non_rotating), and the preparation options
//             (grid, passes, references).
// The perturbations, noise, wind, seed and the other guidance keys do not enter: one catalog serves every
// case of a campaign. Concurrent preparations of one key (several launches) are serialised by
// an exclusive lock on <cache>/catalog-<key>.lock; the file is written atomically
// (feedback_law::write_catalog_file). A cached file that fails its check (read_catalog_file,
// nodes::catalog_mismatch) is moved aside, never deleted, to catalog-<key>.gnccat.rejected-<n>,
// and prepared again.
// `auto` is resolved here, before any node starts (gnc launch, gnc mc, gnc replay, gnc record,
// the benchmarks), and every catalog is checked here, once: the node processes and classes only
// read the prepared file (nodes/shared_catalog.hpp) and never link the optimal-control code.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include "gnc/scenario/scenario.hpp"

namespace gnc::entry_ocp {
struct PrepareOptions;  // gnc/entry_ocp/preparation.hpp (private to gnc_catalog_cache)
}

namespace gnc::catalog_cache {

std::filesystem::path cache_dir();
// options: the preparation of an `auto` catalog (without: the defaults; tests use a small grid).
std::string cache_key(const scenario::Scenario& s);
std::string cache_key(const scenario::Scenario& s, const entry_ocp::PrepareOptions& options);

// The catalog file of the scenario: its named file, or for `auto` the cache file, prepared first
// if missing or if the cached file fails its check (then moved aside; progress lines go to
// `progress`, may be null). Throws std::runtime_error naming the key and the file when it
// cannot be prepared.
std::filesystem::path resolve_catalog(const scenario::Scenario& s, std::ostream* progress = nullptr);
std::filesystem::path resolve_catalog(const scenario::Scenario& s, std::ostream* progress,
                                      const entry_ocp::PrepareOptions& options);

// resolve_catalog with the preparation's progress on stderr, as text: the launcher's
// launch::LaunchOptions::resolve_catalog.
std::string resolve_catalog_file(const scenario::Scenario& s);

// nodes::load_run_scenario, then for a mode that reads the catalog `auto` replaced by the cache
// file (resolve_catalog, progress on `progress`) and the catalog read and checked
// (nodes::check_catalog). Throws scenario::ScenarioError (file:line:column: key: message).
scenario::Scenario load_resolved_scenario(const std::string& path, std::ostream* progress);

}  // namespace gnc::catalog_cache
