// What the analysis tools need to know about a catalog's problem, chosen by the catalog's
// problem identifier: a problem library registers its support for an identifier prefix (the
// rocket car, "rocket_car/", is built in).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "gnc/feedback_law/catalog.hpp"
#include "gnc/sensitivity/constraint_function.hpp"

namespace gnc::feedback_analysis {

// Where a problem's model comes from when the catalog alone does not define it (the entry
// problem needs the scenario's on-board model tables and target).
struct ProblemContext {
  std::string scenario = "scenarios/mpl_nominal.yaml";
};

struct ProblemSupport {
  std::string prefix;  // catalogs whose problem identifier starts with it
  // G(z, p) of the catalog's layout (required).
  std::unique_ptr<sensitivity::ConstraintFunction> (*constraints)(const feedback_law::Catalog&,
                                                                  const ProblemContext&) = nullptr;
  // Name of parameter j (optional).
  const char* (*parameter_name)(int j) = nullptr;
  // Re-solves the sub-problem at p with the NLP solver: true if it found a feasible solution
  // (optional; `gnc analyze correction-space --resolve`). `start` is the catalog reference
  // whose solution may serve as a start value.
  bool (*resolve)(const feedback_law::Catalog&, const ProblemContext&, const Eigen::VectorXd& p, int start) = nullptr;
};

void register_problem(const ProblemSupport& support);

// Throws std::runtime_error naming the identifier when nothing matches.
const ProblemSupport& problem_support(const feedback_law::Catalog& catalog);
// G(z, p) for the catalog, checked against it: the equality constraints at the first
// reference's solution must vanish (max |g_eq| <= 1e-6), else std::runtime_error (the catalog
// was prepared on another problem, e.g. another scenario).
std::unique_ptr<sensitivity::ConstraintFunction> constraints_for(const feedback_law::Catalog& catalog,
                                                                 const ProblemContext& context = {});
std::string parameter_label(const feedback_law::Catalog& catalog, int j);  // name or "p<j+1>"

}  // namespace gnc::feedback_analysis
