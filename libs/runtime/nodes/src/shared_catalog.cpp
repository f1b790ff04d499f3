#include "gnc/nodes/shared_catalog.hpp"

#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry/planet_model.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/trajectory_update/online_update.hpp"

namespace gnc::nodes {

namespace fs = std::filesystem;

namespace {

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

// The decoded file, shared by every run of the process while the file stays the same. Throws
// feedback_law::CatalogError or std::runtime_error naming the file.
std::shared_ptr<const feedback_law::Catalog> shared_catalog(const fs::path& file) {
  static std::mutex mutex;
  static SharedCatalog last;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) feedback_law::read_catalog_file(file);  // throws why: missing, a FIFO, ...
  const CatalogIdentity id = identity(file);
  std::lock_guard<std::mutex> guard(mutex);  // one decode at a time; later runs share it
  if (!last.catalog || !(last.id == id))
    last = SharedCatalog{id, std::make_shared<const feedback_law::Catalog>(feedback_law::read_catalog_file(file))};
  return last.catalog;
}

}  // namespace

fs::path prepared_catalog(const scenario::Scenario& s) {
  const std::string& named = s.guidance.trajectory_update.catalog;
  if (named == "auto")
    throw std::runtime_error(std::string(kCatalogKey) +
                             ": auto is prepared before the nodes start (gnc launch, gnc mc or gnc prepare); "
                             "this process was given no catalog file");
  return fs::path(named);
}

std::shared_ptr<const feedback_law::Catalog> load_catalog(const scenario::Scenario& s) {
  const fs::path file = prepared_catalog(s);
  try {
    return shared_catalog(file);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(kCatalogKey) + ": " + e.what());
  }
}

std::string catalog_mismatch(const feedback_law::Catalog& c, const scenario::Scenario& s) {
  const std::string unfit = trajectory_update::OnlineUpdate::compatible(c, make_entry_problem(s));
  if (!unfit.empty()) {
    const std::string planet = entry::problem_planet_model(c.problem);
    const std::string wanted = entry::planet_model_name(catalog_planet(s));
    return "the catalog does not fit the entry problem (problem '" + c.problem + "'): " + unfit +
           (planet == wanted ? ""
                             : "; it was prepared on the " + planet + " planet, the scenario plans on the " + wanted +
                                   " one (guidance.trajectory_update.catalog_planet)");
  }
  const Eigen::VectorXd p0 = nominal_entry_parameters(s);
  const Eigen::VectorXd& q = c.references.front().data.p0;
  for (int j = 0; j < entry::kNumParams; ++j)
    if (!(std::fabs(q[j] - p0[j]) <= 1e-9 * (1.0 + std::fabs(p0[j]))))
      return std::string("the catalog was prepared for another scenario: its nominal ") + entry::parameter_name(j) +
             " is " + std::to_string(q[j]) + ", the scenario's " + std::to_string(p0[j]) + " (entry and target keys)";
  return {};
}

std::string catalog_problem(const scenario::Scenario& s) {
  try {
    const fs::path file = prepared_catalog(s);
    const std::string unfit = catalog_mismatch(*shared_catalog(file), s);
    return unfit.empty() ? unfit : file.string() + ": " + unfit;
  } catch (const std::exception& e) {
    return e.what();
  }
}

scenario::ScenarioError catalog_error(const scenario::KeyPlaces& places, const std::string& message) {
  const std::string prefix = std::string(kCatalogKey) + ": ";
  return places.error(kCatalogKey, message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
}

void check_catalog(const scenario::Scenario& s, const scenario::KeyPlaces& places) {
  if (const std::string problem = catalog_problem(s); !problem.empty()) throw catalog_error(places, problem);
}

}  // namespace gnc::nodes
