#include "gnc/sensitivity/realtime_update.hpp"

#include <cmath>

namespace gnc::sensitivity {

const char* to_string(RealtimeStatus s) {
  switch (s) {
    case RealtimeStatus::Converged: return "converged";
    case RealtimeStatus::IterationLimit: return "iteration limit";
    case RealtimeStatus::ActiveSetChanged: return "active set changed";
    case RealtimeStatus::Deactivated: return "active inequality deactivated";
    case RealtimeStatus::ContractionViolated: return "relaxed contraction violated";
    case RealtimeStatus::DefectsDiverged: return "defects grew in all states";
    case RealtimeStatus::BadInput: return "bad input";
  }
  return "unknown";
}

Eigen::VectorXd active_values(const SensitivityData& d, const Eigen::VectorXd& z, const Eigen::VectorXd& g) {
  Eigen::VectorXd ga(d.na());
  int a = 0;
  for (int m : d.active_constraints) ga[a++] = g[m];
  for (const ActiveBound& b : d.active_bounds)
    ga[a++] = b.upper ? z[b.variable] - b.bound : b.bound - z[b.variable];
  return ga;
}

Eigen::VectorXd defect_norms(const SensitivityData& d, const Eigen::VectorXd& g) {
  Eigen::VectorXd D(d.nx);
  for (int j = 0; j < d.nx; ++j) D[j] = g.segment(j * d.defects_per_state, d.defects_per_state).norm();  // (5.29)
  return D;
}

namespace {

bool dimensions_ok(const SensitivityData& d, const Eigen::VectorXd& p) {
  const Eigen::Index nz = d.z_offset.size();
  const Eigen::Index na = d.na();
  return p.size() == d.dzdp.cols() && d.dzdp.rows() == nz && d.p0.size() == p.size() &&
         d.dzdq.rows() == nz && d.dzdq.cols() == na && d.mu0.size() == na && d.dmudp.rows() == na &&
         d.dmudp.cols() == p.size() && d.dmudq.rows() == na && d.dmudq.cols() == na &&
         d.z_lower.size() == nz && d.z_upper.size() == nz && d.n_controls <= nz &&
         d.nx * d.defects_per_state <= d.n_eq;
}

}  // namespace

RealtimeResult realtime_update(const SensitivityData& d, const ConstraintFunction& gf,
                               const Eigen::VectorXd& p, const RealtimeOptions& opt) {
  RealtimeResult r;
  if (!dimensions_ok(d, p)) return r;
  const Eigen::Index nz = d.z_offset.size();
  r.z = d.z_offset + d.dzdp * p;          // (5.13b)
  r.mu = d.mu0 + d.dmudp * (p - d.p0);    // (5.12)

  std::vector<char> bound_active(nz, 0), fixed(nz, 0);
  for (const ActiveBound& b : d.active_bounds) bound_active[b.variable] = 1;
  std::vector<char> constraint_active;
  const int n_active_eq_or_ineq = static_cast<int>(d.active_constraints.size());

  Eigen::VectorXd g, ga, prev_defects;
  double prev_error = 0.0;
  for (int k = 1;; ++k) {
    // Newly violated bounds: pure control bounds are fixed (Remark 5.30), others abort.
    for (Eigen::Index i = 0; i < nz; ++i) {
      if (bound_active[i]) continue;
      const bool above = r.z[i] > d.z_upper[i] + opt.activity_tolerance;
      const bool below = r.z[i] < d.z_lower[i] - opt.activity_tolerance;
      if (!above && !below) continue;
      if (opt.clamp_control_bounds && i < d.n_controls) {
        r.z[i] = above ? d.z_upper[i] : d.z_lower[i];
        if (!fixed[i]) r.clamped.push_back(static_cast<int>(i));
        fixed[i] = 1;
      } else {
        r.status = RealtimeStatus::ActiveSetChanged;
        r.culprit = static_cast<int>(i);
        return r;
      }
    }
    gf.evaluate(r.z, p, g);
    if (g.size() < d.n_eq) {
      r.status = RealtimeStatus::BadInput;
      return r;
    }
    if (constraint_active.empty()) {
      constraint_active.assign(g.size(), 0);
      for (int m : d.active_constraints) {
        if (m < 0 || m >= g.size()) {
          r.status = RealtimeStatus::BadInput;
          return r;
        }
        constraint_active[m] = 1;
      }
    }
    ga = active_values(d, r.z, g);
    RealtimeIterate it;
    it.k = k;
    it.error = ga.size() ? ga.cwiseAbs().maxCoeff() : 0.0;
    it.defect_norms = defect_norms(d, g);
    r.history.push_back(it);

    if (it.error <= opt.tolerance) {  // Algorithm 1, line 3
      r.status = RealtimeStatus::Converged;
      return r;
    }
    for (Eigen::Index m = d.n_eq; m < g.size(); ++m) {
      if (!constraint_active[m] && g[m] > opt.activity_tolerance) {
        r.status = RealtimeStatus::ActiveSetChanged;
        r.culprit = static_cast<int>(m);
        return r;
      }
    }
    if (opt.stop_on_deactivation) {
      for (int a = 0; a < d.na(); ++a) {
        const bool inequality = a >= n_active_eq_or_ineq || d.active_constraints[a] >= d.n_eq;
        if (inequality && r.mu[a] < 0.0) {
          r.status = RealtimeStatus::Deactivated;
          r.culprit = a < n_active_eq_or_ineq ? d.active_constraints[a]
                                              : d.active_bounds[a - n_active_eq_or_ineq].variable;
          return r;
        }
      }
    }
    if (k > 1) {
      if (opt.check_contraction && !(opt.contraction_factor * it.error < prev_error)) {  // (5.28)
        r.status = RealtimeStatus::ContractionViolated;
        return r;
      }
      if (opt.check_defects && d.nx > 0) {  // (5.29): continue while one state's defects shrink
        bool any_smaller = false, any_larger = false;
        for (int j = 0; j < d.nx; ++j) {
          any_smaller = any_smaller || it.defect_norms[j] < prev_defects[j];
          any_larger = any_larger || it.defect_norms[j] > prev_defects[j];
        }
        if (!any_smaller && any_larger) {
          r.status = RealtimeStatus::DefectsDiverged;
          return r;
        }
      }
    }
    if (k >= opt.max_iterations) {
      r.status = RealtimeStatus::IterationLimit;
      return r;
    }
    Eigen::VectorXd dz = d.dzdq * ga;  // (5.17), sign convention of sensitivity_data.hpp
    for (Eigen::Index i = 0; i < nz; ++i)
      if (fixed[i]) dz[i] = 0.0;
    r.z -= dz;
    r.mu -= d.dmudq * ga;  // (5.18f)
    prev_error = it.error;
    prev_defects = it.defect_norms;
  }
}

}  // namespace gnc::sensitivity
