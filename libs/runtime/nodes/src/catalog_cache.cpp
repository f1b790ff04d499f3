#include "gnc/nodes/catalog_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include "gnc/entry_ocp/preparation.hpp"
#include "gnc/entry_ocp/preparation_report.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"

namespace gnc::nodes {

namespace fs = std::filesystem;

namespace {

constexpr const char* kKey = "guidance.trajectory_update.catalog";

// A catalog file as last read: a rewritten file (new size or time) is read again.
struct CatalogIdentity {
  fs::path path;
  std::uintmax_t size = 0;
  fs::file_time_type time{};
  bool operator==(const CatalogIdentity& o) const { return path == o.path && size == o.size && time == o.time; }
};

struct SharedCatalog {
  CatalogIdentity id;
  std::shared_ptr<const feedback_law::Catalog> catalog;
};

CatalogIdentity identity(const fs::path& file) {
  std::error_code ec;
  CatalogIdentity id{fs::absolute(file, ec).lexically_normal(), fs::file_size(file, ec), {}};
  if (ec) throw std::runtime_error(file.string() + ": " + ec.message());
  id.time = fs::last_write_time(file, ec);
  if (ec) throw std::runtime_error(file.string() + ": " + ec.message());
  return id;
}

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

fs::path catalog_cache_dir() {
  if (const char* d = std::getenv("GNC_CACHE_DIR"); d && *d) return fs::path(d);
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "gnc";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "gnc";
  return fs::temp_directory_path() / "gnc-cache";
}

std::string catalog_cache_key(const scenario::Scenario& s) {
  Fnv1a h;
  h.text("gnc sensitivity catalog, entry time problem, catalog format " + std::to_string(feedback_law::kCatalogVersion));
  const Eigen::VectorXd p0 = nominal_entry_parameters(s);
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
  const fs::path dir = catalog_cache_dir();
  const std::string key = catalog_cache_key(s);
  const fs::path file = dir / ("catalog-" + key + ".gnccat");
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) return file;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(std::string(kKey) + ": auto: cannot create the cache folder " + dir.string() + ": " + ec.message());
  FileLock lock(dir / ("catalog-" + key + ".lock"));
  if (fs::is_regular_file(file, ec)) return file;  // prepared meanwhile by another process
  if (progress) *progress << "preparing the sensitivity catalog " << file.string() << " (first use of this scenario's problem)\n";
  try {
    const entry::TimeProblem problem = make_entry_problem(s);
    const Eigen::VectorXd p0 = nominal_entry_parameters(s);
    const entry_ocp::PrepareOptions options;
    entry_ocp::Preparation prep = entry_ocp::prepare(problem, p0, options, progress);
    prep.catalog.metadata = entry_ocp::metadata_json(problem, p0, prep, options);
    feedback_law::write_catalog_file(file, prep.catalog);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(kKey) + ": auto: preparing " + file.string() + " failed: " + e.what());
  }
  return file;
}

std::shared_ptr<const feedback_law::Catalog> load_catalog(const scenario::Scenario& s, std::ostream* progress) {
  const fs::path file = resolve_catalog(s, progress);
  static std::mutex mutex;
  static SharedCatalog last;
  try {
    const CatalogIdentity id = identity(file);
    std::lock_guard<std::mutex> guard(mutex);  // one decode at a time; later runs share it
    if (!last.catalog || !(last.id == id))
      last = SharedCatalog{id, std::make_shared<const feedback_law::Catalog>(feedback_law::read_catalog_file(file))};
    return last.catalog;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(kKey) + ": " + e.what());
  }
}

}  // namespace gnc::nodes
