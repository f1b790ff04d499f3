#include "gnc/feedback_analysis/problem_registry.hpp"

#include <stdexcept>
#include <vector>

#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "gnc/rocket_car/study.hpp"

namespace gnc::feedback_analysis {

namespace {

std::unique_ptr<sensitivity::ConstraintFunction> rocket_car_g(const feedback_law::Catalog& c) {
  return std::make_unique<sensitivity::Transcription<rocket_car::RocketCar>>(rocket_car_constraints(c));
}

bool rocket_car_resolve(const feedback_law::Catalog& c, const Eigen::VectorXd& p, int) {
  try {
    rocket_car::solve(c.layout.lu(), c.layout.arcs(), p);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<ProblemSupport>& supports() {
  static std::vector<ProblemSupport> s = {
      ProblemSupport{"rocket_car/", &rocket_car_g, &rocket_car::parameter_name, &rocket_car_resolve}};
  return s;
}

}  // namespace

void register_problem(const ProblemSupport& support) { supports().push_back(support); }

const ProblemSupport& problem_support(const feedback_law::Catalog& c) {
  for (const ProblemSupport& s : supports())
    if (c.problem.compare(0, s.prefix.size(), s.prefix) == 0 && s.constraints) return s;
  std::string known;
  for (const ProblemSupport& s : supports()) known += (known.empty() ? "" : ", ") + s.prefix + "*";
  throw std::runtime_error("catalog problem '" + c.problem + "' is not known to the analysis tools (known: " + known + ")");
}

std::unique_ptr<sensitivity::ConstraintFunction> constraints_for(const feedback_law::Catalog& c) {
  return problem_support(c).constraints(c);
}

std::string parameter_label(const feedback_law::Catalog& c, int j) {
  const ProblemSupport& s = problem_support(c);
  return s.parameter_name ? s.parameter_name(j) : "p" + std::to_string(j + 1);
}

}  // namespace gnc::feedback_analysis
