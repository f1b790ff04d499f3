#include "gnc/nodes/shared_catalog.hpp"

#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>

#include "gnc/feedback_law/catalog_file.hpp"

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

}  // namespace

fs::path prepared_catalog(const scenario::Scenario& s) {
  const std::string& named = s.guidance.trajectory_update.catalog;
  if (named == "auto")
    throw std::runtime_error(std::string(kKey) +
                             ": auto is prepared before the nodes start (gnc launch, gnc mc or gnc prepare); "
                             "this process was given no catalog file");
  return fs::path(named);
}

std::shared_ptr<const feedback_law::Catalog> load_catalog(const scenario::Scenario& s) {
  const fs::path file = prepared_catalog(s);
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
