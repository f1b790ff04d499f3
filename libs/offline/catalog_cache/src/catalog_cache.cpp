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

#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/entry_ocp/preparation_report.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::catalog_cache {

namespace fs = std::filesystem;

namespace {

constexpr const char* kKey = "guidance.trajectory_update.catalog";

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

std::string cache_key(const scenario::Scenario& s) {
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
  const entry_ocp::PrepareOptions o;
  h.number(o.grid.points);
  h.number(o.grid.arcs);
  h.text(entry_ocp::method_name(o.grid.method));
  h.number(o.refine_passes);
  h.number(o.references);
  h.number(o.tnom_end);
  h.number(entry_ocp::kBankStateBound);  // a problem bound in code (entry_nlp.hpp)
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.h));
  return hex;
}

fs::path resolve_catalog(const scenario::Scenario& s, std::ostream* progress) {
  const std::string& named = s.guidance.trajectory_update.catalog;
  if (named != "auto") return fs::path(named);
  const fs::path dir = cache_dir();
  const std::string key = cache_key(s);
  const fs::path file = dir / ("catalog-" + key + ".gnccat");
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) return file;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(std::string(kKey) + ": auto: cannot create the cache folder " + dir.string() + ": " + ec.message());
  FileLock lock(dir / ("catalog-" + key + ".lock"));
  if (fs::is_regular_file(file, ec)) return file;  // prepared meanwhile by another process
  if (progress) *progress << "preparing the sensitivity catalog " << file.string() << " (first use of this scenario's problem)\n";
  try {
    const entry::TimeProblem problem = nodes::make_entry_problem(s);
    const Eigen::VectorXd p0 = nodes::nominal_entry_parameters(s);
    const entry_ocp::PrepareOptions options;
    entry_ocp::Preparation prep = entry_ocp::prepare(problem, p0, options, progress);
    prep.catalog.metadata = entry_ocp::metadata_json(problem, p0, prep, options);
    feedback_law::write_catalog_file(file, prep.catalog);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(kKey) + ": auto: preparing " + file.string() + " failed: " + e.what());
  }
  return file;
}

std::string resolve_catalog_file(const scenario::Scenario& s) { return resolve_catalog(s, &std::cerr).string(); }

scenario::Scenario load_resolved_scenario(const std::string& path, std::ostream* progress) {
  scenario::Scenario s = nodes::load_run_scenario(path);
  if (scenario::uses_catalog(s.guidance.trajectory_update)) {
    try {
      s.guidance.trajectory_update.catalog = resolve_catalog(s, progress).string();
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
  }
  return s;
}

}  // namespace gnc::catalog_cache
