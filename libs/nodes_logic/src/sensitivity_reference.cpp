#include "gnc/nodes/sensitivity_reference.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry/reference_output.hpp"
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
  if (c.np != entry::kNumParams || c.references.empty())
    throw std::invalid_argument("the sensitivity catalog is not one of the entry problem (" + std::to_string(c.np) +
                                " parameters, " + std::to_string(c.references.size()) + " references)");
  const entry::TimeProblem pb = make_entry_problem(s);
  if (c.layout.nx != pb.nx || c.layout.nu != pb.nu || c.layout.nc != pb.nc || c.layout.n_initial != pb.n_initial ||
      c.layout.n_final != pb.n_final || c.layout.free_duration != pb.free_duration)
    throw std::invalid_argument("the sensitivity catalog's layout is not the entry problem's (problem '" + c.problem + "')");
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
      problem_(make_entry_problem(s)),
      target_(entry_target(s)),
      nominal_mass_kg_(s.vehicle.mass_kg),
      g_(problem_, catalog_->layout),
      theta_(*catalog_, g_) {}

msg::ReferenceTrajectory SensitivityReference::nominal() const {
  const sensitivity::SensitivityData& d = catalog_->references.front().data;
  msg::ReferenceTrajectory r = entry::reference_from_solution(problem_, catalog_->layout, d.z0, d.p0, 0.0);
  r.valid = true;
  r.source = msg::ReferenceSource::Sensitivity;
  r.reason = "catalog nominal";
  return r;
}

msg::ReferenceTrajectory SensitivityReference::update(const msg::NavEstimate& nav) {
  const Eigen::VectorXd p = entry::parameters_from_estimate(nav, target_, nominal_mass_kg_);
  const feedback_law::ThetaResult& t = theta_.update(p);
  last_ = &t;
  msg::ReferenceTrajectory r;
  if (t.valid) r = entry::reference_from_solution(problem_, catalog_->layout, t.z(), p, nav.time_s);
  r.valid = t.valid;
  r.source = msg::ReferenceSource::Sensitivity;
  r.reason = t.reason;
  r.iterations = t.iterations;
  return r;
}

}  // namespace gnc::nodes
