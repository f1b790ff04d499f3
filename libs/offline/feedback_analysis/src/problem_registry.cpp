#include "gnc/feedback_analysis/problem_registry.hpp"

#include <stdexcept>
#include <vector>

#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "entry_support.hpp"
#include "gnc/rocket_car/study.hpp"

namespace gnc::feedback_analysis {

namespace {

std::unique_ptr<sensitivity::ConstraintFunction> rocket_car_g(const feedback_law::Catalog& c, const ProblemContext&) {
  return std::make_unique<sensitivity::Transcription<rocket_car::RocketCar>>(rocket_car_constraints(c));
}

bool rocket_car_resolve(const feedback_law::Catalog& c, const ProblemContext&, const Eigen::VectorXd& p, int) {
  try {
    rocket_car::solve(c.layout.lu(), c.layout.arcs(), p);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<ProblemSupport>& supports() {
  static std::vector<ProblemSupport> s = {
      ProblemSupport{"rocket_car/", &rocket_car_g, &rocket_car::parameter_name, &rocket_car_resolve}, entry_support()};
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

std::unique_ptr<sensitivity::ConstraintFunction> constraints_for(const feedback_law::Catalog& c,
                                                                 const ProblemContext& context) {
  std::unique_ptr<sensitivity::ConstraintFunction> g = problem_support(c).constraints(c, context);
  const sensitivity::SensitivityData& d = c.references.front().data;
  Eigen::VectorXd v;
  g->evaluate(d.z0, d.p0, v);
  const double e = d.n_eq > 0 ? v.head(d.n_eq).cwiseAbs().maxCoeff() : 0.0;
  if (!(e <= 1e-6))
    throw std::runtime_error("catalog problem '" + c.problem + "' does not match the problem built for it (max |g_eq| = " +
                             std::to_string(e) + " at the first reference; another scenario?)");
  return g;
}

std::string parameter_label(const feedback_law::Catalog& c, int j) {
  const ProblemSupport& s = problem_support(c);
  return s.parameter_name ? s.parameter_name(j) : "p" + std::to_string(j + 1);
}

}  // namespace gnc::feedback_analysis
