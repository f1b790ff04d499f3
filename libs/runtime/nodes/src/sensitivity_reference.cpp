#include "gnc/nodes/sensitivity_reference.hpp"

#include <stdexcept>
#include <string>

#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/nodes/shared_catalog.hpp"

namespace gnc::nodes {

namespace {

// The catalog must have been prepared for this scenario's problem.
std::shared_ptr<const feedback_law::Catalog> checked(std::shared_ptr<const feedback_law::Catalog> shared,
                                                     const scenario::Scenario& s) {
  if (!shared) throw std::invalid_argument("no sensitivity catalog");
  const std::string bad = feedback_law::validate(*shared);
  if (!bad.empty()) throw std::invalid_argument("inconsistent sensitivity catalog: " + bad);
  const std::string unfit = catalog_mismatch(*shared, s);
  if (!unfit.empty()) throw std::invalid_argument(unfit);
  return shared;
}

}  // namespace

SensitivityReference::SensitivityReference(const scenario::Scenario& s,
                                           std::shared_ptr<const feedback_law::Catalog> catalog)
    : catalog_(checked(std::move(catalog), s)),
      update_(*catalog_, make_entry_problem(s), entry_target(s), s.vehicle.mass_kg, online_update_options(s)) {}

}  // namespace gnc::nodes
