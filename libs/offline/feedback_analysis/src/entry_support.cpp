#include "entry_support.hpp"

#include "gnc/entry/parameters.hpp"
#include "gnc/entry/time_problem.hpp"
#include "gnc/entry_ocp/nominal.hpp"
#include "gnc/nodes/entry_problem_factory.hpp"
#include "gnc/scenario/load.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::feedback_analysis {

namespace {

entry::TimeProblem problem(const ProblemContext& context) {
  return nodes::make_entry_problem(scenario::load_scenario(context.scenario));
}

std::unique_ptr<sensitivity::ConstraintFunction> constraints(const feedback_law::Catalog& c, const ProblemContext& context) {
  return std::make_unique<sensitivity::Transcription<entry::TimeProblem>>(problem(context), c.layout);
}

bool resolve(const feedback_law::Catalog& c, const ProblemContext& context, const Eigen::VectorXd& p, int start) {
  static thread_local std::string cached_scenario;
  static thread_local std::unique_ptr<entry::TimeProblem> pb;
  if (!pb || cached_scenario != context.scenario) {
    pb = std::make_unique<entry::TimeProblem>(problem(context));
    cached_scenario = context.scenario;
  }
  const entry_ocp::Solved s = entry_ocp::solve_warm(*pb, c.layout, p, c.references[start].data.z0);
  return s.solution.success;
}

}  // namespace

ProblemSupport entry_support() { return ProblemSupport{"mars_entry/time/", &constraints, &entry::parameter_name, &resolve}; }

}  // namespace gnc::feedback_analysis
