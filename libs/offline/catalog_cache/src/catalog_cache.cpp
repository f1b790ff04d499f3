#include "gnc/catalog_cache/catalog_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>

#include "gnc/entry/planet_model.hpp"
#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/entry_ocp/preparation_report.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "gnc/nodes/shared_catalog.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/load.hpp"

namespace gnc::catalog_cache {

namespace fs = std::filesystem;

namespace {

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  }
  void text(const std::string& s) { bytes(s.data(), s.size() + 1); }  // with the terminating 0
  void number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    text(b);
  }
  void table(const std::string& path) {  // "builtin", or the file's bytes
    text(path == "builtin" ? path : "file");
    if (path == "builtin") return;
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot read the table for the catalog cache key");
    const std::string content((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    text(content);
  }
};

// An exclusive advisory lock held for the object's lifetime.
class FileLock {
 public:
  explicit FileLock(const fs::path& p) : fd_(::open(p.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) throw std::runtime_error(p.string() + ": cannot lock the catalog cache");
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

}  // namespace

fs::path cache_dir() {
  if (const char* d = std::getenv("GNC_CACHE_DIR"); d && *d) return fs::path(d);
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "gnc";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "gnc";
  return fs::temp_directory_path() / "gnc-cache";
}

std::string cache_key(const scenario::Scenario& s) { return cache_key(s, entry_ocp::PrepareOptions{}); }

std::string cache_key(const scenario::Scenario& s, const entry_ocp::PrepareOptions& o) {
  Fnv1a h;
  h.text("gnc sensitivity catalog, entry time problem, catalog format " + std::to_string(feedback_law::kCatalogVersion));
  const Eigen::VectorXd p0 = nodes::nominal_entry_parameters(s);
  for (int j = 0; j < p0.size(); ++j) h.number(p0[j]);
  h.number(s.target.velocity_mps);
  h.number(s.vehicle.mass_kg);
  h.number(s.vehicle.reference_area_m2);
  h.number(s.vehicle.nose_radius_m);
  h.table(s.atmosphere.table);
  h.table(s.aerodynamics.table);
  h.number(o.grid.points);
  h.number(o.grid.arcs);
  h.text(entry_ocp::method_name(o.grid.method));
  h.number(o.refine_passes);
  h.number(o.references);
  h.number(o.tnom_end);
  h.number(entry_ocp::kBankStateBound);  // a problem bound in code (entry_nlp.hpp)
  // The planet model (entry/planet_model.hpp); the thesis's non-rotating one adds nothing, so
  // the keys of the catalogs prepared before the option stay what they were.
  const std::string planet = entry::problem_suffix(nodes::catalog_planet(s));
  if (!planet.empty()) h.text(planet);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.h));
  return hex;
}

namespace {

// Empty if the file is a catalog of the scenario's problem (read through the shared decode).
std::string file_problem(const fs::path& file, const scenario::Scenario& s) {
  scenario::Scenario named = s;
  named.guidance.trajectory_update.catalog = file.string();
  return nodes::catalog_problem(named);
}

// The first free <file>.rejected-<n>.
fs::path aside_name(const fs::path& file) {
  for (int n = 1;; ++n) {
    fs::path p = file;
    p += ".rejected-" + std::to_string(n);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(p, ec))) return p;
  }
}

}  // namespace

fs::path resolve_catalog(const scenario::Scenario& s, std::ostream* progress) {
  return resolve_catalog(s, progress, entry_ocp::PrepareOptions{});
}

fs::path resolve_catalog(const scenario::Scenario& s, std::ostream* progress, const entry_ocp::PrepareOptions& options) {
  const std::string& named = s.guidance.trajectory_update.catalog;
  if (named != "auto") return fs::path(named);
  const fs::path dir = cache_dir();
  const std::string key = cache_key(s, options);
  const fs::path file = dir / ("catalog-" + key + ".gnccat");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(file, ec)) && file_problem(file, s).empty()) return file;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(std::string(nodes::kCatalogKey) + ": auto: cannot create the cache folder " + dir.string() + ": " + ec.message());
  FileLock lock(dir / ("catalog-" + key + ".lock"));
  if (fs::exists(fs::symlink_status(file, ec))) {  // bad, or prepared meanwhile by another process
    const std::string problem = file_problem(file, s);
    if (problem.empty()) return file;
    const fs::path aside = aside_name(file);
    fs::rename(file, aside, ec);
    if (ec)
      throw std::runtime_error(std::string(nodes::kCatalogKey) + ": auto: the cached catalog " + file.string() + " fails its check (" +
                               problem + ") and cannot be moved aside: " + ec.message());
    if (progress)
      *progress << "the cached catalog " << file.string() << " fails its check (" << problem << "): moved aside to "
                << aside.string() << "\n";
  }
  if (progress) *progress << "preparing the sensitivity catalog " << file.string() << " (first use of this scenario's problem)\n";
  try {
    const entry::TimeProblem problem = nodes::make_entry_problem(s);
    const Eigen::VectorXd p0 = nodes::nominal_entry_parameters(s);
    entry_ocp::Preparation prep = entry_ocp::prepare(problem, p0, options, progress);
    prep.catalog.metadata = entry_ocp::metadata_json(problem, p0, prep, options);
    feedback_law::write_catalog_file(file, prep.catalog);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(nodes::kCatalogKey) + ": auto: preparing " + file.string() + " failed: " + e.what());
  }
  return file;
}

std::string resolve_catalog_file(const scenario::Scenario& s) { return resolve_catalog(s, &std::cerr).string(); }

scenario::Scenario load_resolved_scenario(const std::string& path, std::ostream* progress) {
  scenario::KeyPlaces places;
  scenario::Scenario s = nodes::load_run_scenario(path, &places);
  if (scenario::uses_catalog(s.guidance.trajectory_update)) {
    try {
      s.guidance.trajectory_update.catalog = resolve_catalog(s, progress).string();
    } catch (const std::runtime_error& e) {
      throw nodes::catalog_error(places, e.what());
    }
    nodes::check_catalog(s, places);
  }
  return s;
}

}  // namespace gnc::catalog_cache
