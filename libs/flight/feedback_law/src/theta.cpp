#include "gnc/feedback_law/theta.hpp"

#include "gnc/feedback_law/reference_interpolation.hpp"

namespace gnc::feedback_law {

Theta::Theta(const Catalog& catalog, const sensitivity::ConstraintFunction& g, const ThetaOptions& options)
    : c_(catalog), g_(g), options_(options), search_(catalog) {}

const ThetaResult& Theta::update(const Eigen::VectorXd& p, sensitivity::RealtimeClock clock) {
  ThetaResult& r = result_;
  r.valid = false;
  r.interpolated = false;
  r.iterations = 0;
  r.error = 0.0;
  r.timings = ThetaTimings{};
  if (p.size() != c_.np) {
    r.status = sensitivity::RealtimeStatus::BadInput;
    r.reason = sensitivity::to_string(r.status);
    r.reference = NearestReference{};
    return r;
  }
  const double t0 = clock();
  r.reference = search_.find(p.data());  // Algorithm 3, lines 3-5
  const double t1 = clock();
  const NearestReference& n = r.reference;
  const sensitivity::SensitivityData* data = &c_.references[n.lower].data;
  if (n.upper != n.lower) {
    const sensitivity::SensitivityData& b = c_.references[n.upper].data;
    if (options_.interpolate && same_active_set(*data, b)) {  // lines 7-27
      interpolate_reference(*data, b, n.s, interpolated_);
      if (c_.with_nominal()) {  // line 9: the solution at tau(r) from the nominal, p(r) = p0(tau(r))
        reference_solution(c_, n.lower, n.s, n.tau, interpolated_.z0, scratch_);
        interpolated_.p0 = c_.dense_p.col(n.dense);
      }
      data = &interpolated_;
      r.interpolated = true;
    } else if (n.s >= 0.5) {
      data = &b;  // different arcs (or no interpolation): the nearer reference
    }
  }
  const double t2 = clock();
  sensitivity::RealtimeTimings rt;
  sensitivity::realtime_update(*data, g_, p, options_.realtime, r.realtime, workspace_, &rt, clock);  // lines 28-34
  const double t3 = clock();
  r.status = r.realtime.status;
  r.reason = sensitivity::to_string(r.status);
  r.valid = r.status == sensitivity::RealtimeStatus::Converged;
  r.iterations = r.realtime.history.empty() ? 0 : static_cast<int>(r.realtime.history.size()) - 1;
  r.error = r.realtime.history.empty() ? 0.0 : r.realtime.history.back().error;
  r.timings.nearest_search = t1 - t0;
  r.timings.interpolation = t2 - t1;
  r.timings.p_step = rt.p_step;
  r.timings.q_step = rt.q_step;
  r.timings.constraints = rt.constraints;
  r.timings.total = t3 - t0;
  return r;
}

}  // namespace gnc::feedback_law
