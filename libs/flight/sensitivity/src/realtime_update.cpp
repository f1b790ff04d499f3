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

namespace {

// s (z_i - b) of the bound constraint s (z_i - b) <= 0 (sensitivity_data.hpp).
double bound_value(const ActiveBound& b, const Eigen::VectorXd& z) {
  return b.upper ? z[b.variable] - b.bound : b.bound - z[b.variable];
}

void active_values_into(const SensitivityData& d, const Eigen::VectorXd& z, const Eigen::VectorXd& g,
                        Eigen::VectorXd& ga) {
  ga.resize(d.na());
  int a = 0;
  for (int m : d.active_constraints) ga[a++] = g[m];
  for (const ActiveBound& b : d.active_bounds) ga[a++] = bound_value(b, z);
}

void defect_norms_into(const SensitivityData& d, const Eigen::VectorXd& g, Eigen::VectorXd& D) {
  D.resize(d.nx);
  for (int j = 0; j < d.nx; ++j) D[j] = g.segment(j * d.defects_per_state, d.defects_per_state).norm();  // (5.29)
}

// Index of the activation of variable i's upper (or lower) bound, -1 if the data has none.
int activation_of(const SensitivityData& d, int i, bool upper) {
  for (std::size_t a = 0; a < d.activations.size(); ++a)
    if (d.activations[a].bound.variable == i && d.activations[a].bound.upper == upper) return static_cast<int>(a);
  return -1;
}

bool has_multipliers(const SensitivityData& d) { return d.mu0.size() > 0 || d.dmudp.size() > 0 || d.dmudq.size() > 0; }

bool dimensions_ok(const SensitivityData& d, const Eigen::VectorXd& p) {
  const Eigen::Index nz = d.z0.size();
  const Eigen::Index na = d.na();
  const bool multipliers_ok = !has_multipliers(d) || (d.mu0.size() == na && d.dmudp.rows() == na &&
                                                      d.dmudp.cols() == p.size() && d.dmudq.rows() == na &&
                                                      d.dmudq.cols() == na);
  for (const BoundActivation& a : d.activations)
    if (a.direction.size() != nz || a.bound.variable < 0 || a.bound.variable >= nz) return false;
  return p.size() == d.dzdp.cols() && d.dzdp.rows() == nz && d.p0.size() == p.size() && d.dzdq.rows() == nz &&
         d.dzdq.cols() == na && multipliers_ok && d.z_lower.size() == nz && d.z_upper.size() == nz &&
         d.n_controls <= nz && d.nx * d.defects_per_state <= d.n_eq;
}

}  // namespace

Eigen::VectorXd active_values(const SensitivityData& d, const Eigen::VectorXd& z, const Eigen::VectorXd& g) {
  Eigen::VectorXd ga;
  active_values_into(d, z, g, ga);
  return ga;
}

Eigen::VectorXd defect_norms(const SensitivityData& d, const Eigen::VectorXd& g) {
  Eigen::VectorXd D;
  defect_norms_into(d, g, D);
  return D;
}

RealtimeResult realtime_update(const SensitivityData& d, const ConstraintFunction& gf, const Eigen::VectorXd& p,
                               const RealtimeOptions& opt) {
  RealtimeResult r;
  RealtimeWorkspace w;
  realtime_update(d, gf, p, opt, r, w);
  return r;
}

void realtime_update(const SensitivityData& d, const ConstraintFunction& gf, const Eigen::VectorXd& p,
                     const RealtimeOptions& opt, RealtimeResult& r, RealtimeWorkspace& w, RealtimeTimings* timings,
                     RealtimeClock clock) {
  RealtimeTimings local;
  RealtimeTimings& t = timings ? *timings : local;
  t = RealtimeTimings{};
  r.status = RealtimeStatus::BadInput;
  r.culprit = -1;
  r.culprit_is_variable = false;
  r.clamped.clear();
  r.activated.clear();
  int n_history = 0;
  bool multipliers = false;
  int n_steps = 0;  // corrector steps taken
  auto finish = [&](RealtimeStatus s) {
    r.status = s;
    r.history.resize(static_cast<std::size_t>(n_history));
    if (multipliers && n_steps > 0) {
      // (5.18f) is linear in g_a: the rows that no criterion reads get the sum of all steps'
      // corrections in one product instead of one per step (equal up to rounding).
      w.dmu.noalias() = d.dmudq * w.ga_sum;
      for (int a = 0; a < d.na(); ++a)
        if (!w.inequality_row[static_cast<std::size_t>(a)]) r.mu[a] -= w.dmu[a];
    }
  };
  if (!dimensions_ok(d, p)) return finish(RealtimeStatus::BadInput);
  const Eigen::Index nz = d.z0.size();
  multipliers = has_multipliers(d);

  double t0 = clock();
  w.dp = p - d.p0;
  w.dz.noalias() = d.dzdp * w.dp;
  r.z = d.z0 + w.dz;  // (5.13b)
  if (multipliers) {
    r.mu = d.mu0;
    r.mu.noalias() += d.dmudp * w.dp;  // (5.12)
  } else {
    r.mu.resize(0);
  }
  double t1 = clock();
  t.p_step += t1 - t0;

  w.bound_active.assign(static_cast<std::size_t>(nz), 0);
  w.fixed.assign(static_cast<std::size_t>(nz), 0);
  for (const ActiveBound& b : d.active_bounds) w.bound_active[b.variable] = 1;
  w.constraint_active.clear();
  w.activations.clear();
  const int n_active_eq_or_ineq = static_cast<int>(d.active_constraints.size());
  // Active inequalities (constraints m >= n_eq and bounds): their multipliers are updated at
  // every step for the deactivation criterion, the others once at the end (finish).
  w.inequality_row.assign(static_cast<std::size_t>(d.na()), 0);
  w.inequality_rows.clear();
  for (int a = 0; a < d.na(); ++a)
    if (a >= n_active_eq_or_ineq || d.active_constraints[a] >= d.n_eq) {
      w.inequality_row[static_cast<std::size_t>(a)] = 1;
      w.inequality_rows.push_back(a);
    }
  if (multipliers) w.ga_sum.setZero(d.na());

  double prev_error = 0.0;
  int n_pairs = 0;  // Broyden pairs in use
  for (int k = 1;; ++k) {
    t0 = clock();
    // Newly violated bounds: pure control bounds are fixed (Remark 5.30), bounds the data can
    // activate are activated, others abort. An activation moves other variables too, so the
    // scan restarts after one.
    for (bool rescan = true; rescan;) {
      rescan = false;
      for (Eigen::Index i = 0; i < nz && !rescan; ++i) {
        if (w.bound_active[i]) continue;
        const bool above = r.z[i] > d.z_upper[i] + opt.activity_tolerance;
        const bool below = r.z[i] < d.z_lower[i] - opt.activity_tolerance;
        if (!above && !below) continue;
        if (opt.clamp_control_bounds && i < d.n_controls) {
          r.z[i] = above ? d.z_upper[i] : d.z_lower[i];
          if (!w.fixed[i]) r.clamped.push_back(static_cast<int>(i));
          w.fixed[i] = 1;
          continue;
        }
        const int a = opt.activate_bounds ? activation_of(d, static_cast<int>(i), above) : -1;
        if (a < 0) {
          r.culprit = static_cast<int>(i);
          r.culprit_is_variable = true;
          t.constraints += clock() - t0;
          return finish(RealtimeStatus::ActiveSetChanged);
        }
        const BoundActivation& b = d.activations[a];
        r.z -= b.direction * bound_value(b.bound, r.z);  // onto the bound (dz/dp_aug of the Taylor step)
        w.bound_active[i] = 1;
        w.activations.push_back(a);
        r.activated.push_back(static_cast<int>(i));
        rescan = true;
      }
    }
    gf.evaluate(r.z, p, w.g);
    const Eigen::VectorXd& g = w.g;
    if (g.size() < d.n_eq) return finish(RealtimeStatus::BadInput);
    if (w.constraint_active.empty()) {
      w.constraint_active.assign(static_cast<std::size_t>(g.size()), 0);
      for (int m : d.active_constraints) {
        if (m < 0 || m >= g.size()) return finish(RealtimeStatus::BadInput);
        w.constraint_active[m] = 1;
      }
    }
    active_values_into(d, r.z, g, w.ga);
    if (static_cast<int>(r.history.size()) < k) r.history.emplace_back();
    RealtimeIterate& it = r.history[k - 1];
    n_history = k;
    it.k = k;
    it.error = w.ga.size() ? w.ga.cwiseAbs().maxCoeff() : 0.0;
    defect_norms_into(d, g, it.defect_norms);
    t.constraints += clock() - t0;

    // An inactive inequality above its bound is checked before convergence: a converged
    // iterate that violates one is not feasible (criterion 2).
    for (Eigen::Index m = d.n_eq; m < g.size(); ++m) {
      if (!w.constraint_active[m] && g[m] > opt.activity_tolerance) {
        r.culprit = static_cast<int>(m);
        return finish(RealtimeStatus::ActiveSetChanged);
      }
    }
    if (it.error <= opt.tolerance) return finish(RealtimeStatus::Converged);  // Algorithm 1, line 3
    if (multipliers && opt.stop_on_deactivation) {
      for (int a : w.inequality_rows) {
        if (r.mu[a] < 0.0) {
          r.culprit = a < n_active_eq_or_ineq ? d.active_constraints[a]
                                              : d.active_bounds[a - n_active_eq_or_ineq].variable;
          r.culprit_is_variable = a >= n_active_eq_or_ineq;
          return finish(RealtimeStatus::Deactivated);
        }
      }
    }
    if (k > 1) {
      if (opt.check_contraction && !(opt.contraction_factor * it.error < prev_error))  // (5.28)
        return finish(RealtimeStatus::ContractionViolated);
      if (opt.check_defects && d.nx > 0) {  // (5.29): continue while one state's defects shrink
        bool any_smaller = false, any_larger = false;
        for (int j = 0; j < d.nx; ++j) {
          any_smaller = any_smaller || it.defect_norms[j] < w.prev_defects[j];
          any_larger = any_larger || it.defect_norms[j] > w.prev_defects[j];
        }
        if (!any_smaller && any_larger) return finish(RealtimeStatus::DefectsDiverged);
      }
    }
    if (k >= opt.max_iterations) return finish(RealtimeStatus::IterationLimit);
    t0 = clock();
    w.dz.noalias() = d.dzdq * w.ga;  // (5.17), sign convention of sensitivity_data.hpp
    if (opt.broyden) {
      // H_k g = dzdq g + sum_i u_i (y_i^T g) / (y_i^T y_i) (columns of bu, scaled y of by).
      for (int i = 0; i < n_pairs; ++i) w.dz.noalias() += w.bu.col(i) * w.by.col(i).dot(w.ga);
    }
    for (Eigen::Index i = 0; i < nz; ++i)
      if (w.fixed[i]) w.dz[i] = 0.0;
    for (int a : w.activations) {  // dz/dq_aug g_aug: the activated bound stays on its bound
      const BoundActivation& b = d.activations[a];
      const double s = b.bound.upper ? 1.0 : -1.0;
      w.dz -= b.direction * (s * w.dz[b.bound.variable] - bound_value(b.bound, r.z));
    }
    if (opt.broyden && k > 1) {
      // Bad Broyden update from s = z[k] - z[k-1] = -H_{k-1} g_a[k-1] and y = g_a[k] - g_a[k-1]:
      // H_k = H_{k-1} + (s - H_{k-1} y) y^T / (y^T y), where s - H_{k-1} y = -H_{k-1} g_a[k],
      // so H_k g_a[k] = H_{k-1} g_a[k] (1 - y^T g_a[k] / y^T y): one product with dz/dq per step.
      w.prev_ga = w.ga - w.prev_ga;  // y
      const double yy = w.prev_ga.squaredNorm();
      if (yy > 0.0) {
        if (w.bu.rows() != nz || w.bu.cols() <= n_pairs) w.bu.conservativeResize(nz, n_pairs + 8);
        if (w.by.rows() != w.ga.size() || w.by.cols() <= n_pairs) w.by.conservativeResize(w.ga.size(), n_pairs + 8);
        w.bu.col(n_pairs) = -w.dz;
        w.by.col(n_pairs) = w.prev_ga / yy;
        w.dz *= 1.0 - w.by.col(n_pairs).dot(w.ga);
        ++n_pairs;
      }
    }
    if (opt.broyden) w.prev_ga = w.ga;
    r.z -= w.dz;
    if (multipliers) {  // (5.18f): the rows the deactivation criterion reads now, the rest in finish
      w.ga_sum += w.ga;
      for (int a : w.inequality_rows) r.mu[a] -= d.dmudq.row(a).dot(w.ga);
    }
    ++n_steps;
    t.q_step += clock() - t0;
    prev_error = it.error;
    w.prev_defects = it.defect_norms;
  }
}

}  // namespace gnc::sensitivity
