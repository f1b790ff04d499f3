#include "gnc/nodes/sensitivity_reference.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gnc/entry/parameters.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"

namespace gnc::nodes {

namespace {

// The catalog must have been prepared for this scenario's problem.
std::shared_ptr<const feedback_law::Catalog> checked(std::shared_ptr<const feedback_law::Catalog> shared,
                                                     const scenario::Scenario& s) {
  if (!shared) throw std::invalid_argument("no sensitivity catalog");
  const feedback_law::Catalog& c = *shared;
  const std::string bad = feedback_law::validate(c);
  if (!bad.empty()) throw std::invalid_argument("inconsistent sensitivity catalog: " + bad);
  const std::string unfit = trajectory_update::OnlineUpdate::compatible(c, make_entry_problem(s));
  if (!unfit.empty()) throw std::invalid_argument("sensitivity catalog (problem '" + c.problem + "'): " + unfit);
  const Eigen::VectorXd p0 = nominal_entry_parameters(s);
  const Eigen::VectorXd& q = c.references.front().data.p0;
  for (int j = 0; j < entry::kNumParams; ++j) {
    if (!(std::fabs(q[j] - p0[j]) <= 1e-9 * (1.0 + std::fabs(p0[j]))))
      throw std::invalid_argument(std::string("the sensitivity catalog was prepared for another scenario: its nominal ") +
                                  entry::parameter_name(j) + " is " + std::to_string(q[j]) + ", the scenario's " +
                                  std::to_string(p0[j]) + " (entry and target keys)");
  }
  return shared;
}

}  // namespace

SensitivityReference::SensitivityReference(const scenario::Scenario& s,
                                           std::shared_ptr<const feedback_law::Catalog> catalog)
    : catalog_(checked(std::move(catalog), s)),
      update_(*catalog_, make_entry_problem(s), entry_target(s), s.vehicle.mass_kg, online_update_options(s)) {}

}  // namespace gnc::nodes
