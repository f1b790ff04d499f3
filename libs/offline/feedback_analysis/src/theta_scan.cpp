#include "gnc/feedback_analysis/theta_scan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>

#include "gnc/feedback_law/reference_interpolation.hpp"

namespace gnc::feedback_analysis {

using feedback_law::Catalog;

std::string constraint_name(const Catalog& c, int m) {
  const sensitivity::Layout& L = c.layout;
  char b[96];
  if (m < 0 || m >= L.ng()) std::snprintf(b, sizeof b, "g[%d]?", m);
  else if (m < L.n_defects()) std::snprintf(b, sizeof b, "defect(state %d, arc %d)", m / L.arcs(), m % L.arcs());
  else if (m < L.n_defects() + L.n_initial) std::snprintf(b, sizeof b, "initial %d", m - L.n_defects());
  else if (m < L.n_eq()) std::snprintf(b, sizeof b, "final %d", m - L.n_defects() - L.n_initial);
  else std::snprintf(b, sizeof b, "path %d @ %d", (m - L.n_eq()) / L.lu(), (m - L.n_eq()) % L.lu());
  return b;
}

std::string variable_name(const Catalog& c, int i) {
  const sensitivity::Layout& L = c.layout;
  char b[64];
  if (i < 0 || i >= L.nz()) std::snprintf(b, sizeof b, "z[%d]?", i);
  else if (i < L.n_controls()) std::snprintf(b, sizeof b, "u(%d,%d)", i % L.lu(), i / L.lu());
  else if (L.free_duration && i == L.td()) std::snprintf(b, sizeof b, "t_d");
  else std::snprintf(b, sizeof b, "x(%d,%d)", (i - L.n_controls()) % L.lx(), (i - L.n_controls()) / L.lx());
  return b;
}

namespace {

std::string bound_name(const Catalog& c, const sensitivity::ActiveBound& b) {
  return variable_name(c, b.variable) + (b.upper ? " <= ub" : " >= lb");
}

ReferenceActiveSet active_set_of(const Catalog& c, int i) {
  const sensitivity::SensitivityData& d = c.references[i].data;
  ReferenceActiveSet a;
  a.reference = i;
  a.tau = c.references[i].tau;
  a.n_active_constraints = static_cast<int>(d.active_constraints.size());
  a.n_active_inequalities = static_cast<int>(
      std::count_if(d.active_constraints.begin(), d.active_constraints.end(), [&](int m) { return m >= d.n_eq; }));
  a.n_active_bounds = static_cast<int>(d.active_bounds.size());
  if (i == 0) return a;
  const sensitivity::SensitivityData& p = c.references[i - 1].data;
  std::set<std::string> now, before;
  for (int m : d.active_constraints) now.insert(constraint_name(c, m));
  for (const auto& b : d.active_bounds) now.insert(bound_name(c, b));
  for (int m : p.active_constraints) before.insert(constraint_name(c, m));
  for (const auto& b : p.active_bounds) before.insert(bound_name(c, b));
  std::set_difference(now.begin(), now.end(), before.begin(), before.end(), std::back_inserter(a.added));
  std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(a.removed));
  return a;
}

// The reference whose active set Theta used (theta.cpp: interpolated pairs share lower's set).
const sensitivity::SensitivityData& used_data(const Catalog& c, const ThetaScanPoint& pt) {
  const feedback_law::NearestReference& n = pt.reference;
  return c.references[!pt.interpolated && n.upper != n.lower && n.s >= 0.5 ? n.upper : n.lower].data;
}

void run(const Catalog& c, const sensitivity::ConstraintFunction& g, feedback_law::Theta& theta,
         feedback_law::Theta& first, const Eigen::VectorXd& p, ThetaScanPoint& pt) {
  const feedback_law::ThetaResult& r = theta.update(p);
  pt.reference = r.reference;
  pt.interpolated = r.interpolated;
  pt.same_active_set = r.reference.upper == r.reference.lower ||
                       feedback_law::same_active_set(c.references[r.reference.lower].data,
                                                     c.references[r.reference.upper].data);
  pt.valid = r.valid;
  pt.reason = r.reason;
  pt.iterations = r.iterations;
  for (const auto& it : r.realtime.history) pt.errors.push_back(it.error);
  Eigen::VectorXd gz;
  if (r.realtime.culprit >= 0) {
    if (r.realtime.culprit_is_variable) {
      const int i = r.realtime.culprit;
      pt.culprit = variable_name(c, i);
      const sensitivity::SensitivityData& d = used_data(c, pt);
      const double z = r.z()[i];
      pt.culprit_value = z > d.z_upper[i] ? z - d.z_upper[i] : z < d.z_lower[i] ? z - d.z_lower[i] : 0.0;
    } else {
      pt.culprit = constraint_name(c, r.realtime.culprit);
      g.evaluate(r.z(), p, gz);
      pt.culprit_value = gz[r.realtime.culprit];
    }
  }
  // the active constraint with the largest |g_a| after the Taylor step (0 corrector steps)
  const feedback_law::ThetaResult& f = first.update(p);
  if (f.realtime.history.empty()) return;
  g.evaluate(f.z(), p, gz);
  const sensitivity::SensitivityData& d = used_data(c, pt);
  double worst = -1.0;
  for (int m : d.active_constraints)
    if (std::abs(gz[m]) > worst) worst = std::abs(gz[m]), pt.worst = constraint_name(c, m);
  for (const auto& b : d.active_bounds) {
    const double v = std::abs(f.z()[b.variable] - b.bound);
    if (v > worst) worst = v, pt.worst = bound_name(c, b);
  }
}

}  // namespace

ThetaScan theta_scan(const Catalog& c, const sensitivity::ConstraintFunction& g, const ThetaScanOptions& o) {
  ThetaScan scan;
  feedback_law::Theta theta(c, g, o.theta);
  feedback_law::ThetaOptions fo = o.theta;
  fo.realtime.max_iterations = 1;
  feedback_law::Theta first(c, g, fo);
  for (int i = 0; i < c.lp(); ++i) {
    scan.references.push_back(active_set_of(c, i));
    ThetaScanPoint pt;
    pt.kind = "reference";
    pt.index = i;
    pt.tau = c.references[i].tau;
    run(c, g, theta, first, c.references[i].data.p0, pt);
    pt.exact = theta.update(c.references[i].data.p0).z() == c.references[i].data.z0;
    scan.points.push_back(std::move(pt));
  }
  for (int k = 0; k < static_cast<int>(c.dense_tau.size()); ++k) {
    const Eigen::VectorXd p0 = c.dense_p.col(k);
    ThetaScanPoint pt;
    pt.kind = "dense";
    pt.index = k;
    pt.tau = c.dense_tau[k];
    run(c, g, theta, first, p0, pt);
    scan.points.push_back(std::move(pt));
    if (!o.offsets) continue;
    for (double step : o.steps)
      for (int j = 0; j < c.np; ++j)
        for (double sign : {-1.0, 1.0}) {
          Eigen::VectorXd p = p0;
          p[j] += sign * step * std::max(std::abs(p0[j]), 1e-2);
          ThetaScanPoint q;
          q.kind = "offset";
          q.index = k;
          q.parameter = j;
          q.step = sign * step;
          q.tau = c.dense_tau[k];
          run(c, g, theta, first, p, q);
          scan.points.push_back(std::move(q));
        }
  }
  return scan;
}

void print_theta_scan(const ThetaScan& s, std::ostream& out) {
  char b[512];
  out << "references: active constraints (inequalities), active bounds, change against the previous one\n";
  for (const ReferenceActiveSet& a : s.references) {
    std::snprintf(b, sizeof b, "  ref %2d tau %.4f: %d (%d ineq), %d bounds", a.reference, a.tau, a.n_active_constraints,
                  a.n_active_inequalities, a.n_active_bounds);
    out << b;
    for (const auto& x : a.added) out << " +" << x;
    for (const auto& x : a.removed) out << " -" << x;
    out << "\n";
  }
  out << "kind      idx par   step     tau    lo  up     s   int same valid exact it  err0      errN      reason / culprit / worst at Taylor step\n";
  for (const ThetaScanPoint& p : s.points) {
    std::snprintf(b, sizeof b, "%-9s %3d %3d %+.0e %.4f %3d %3d %.3f %d   %d    %d     %d  %2d %.2e %.2e %s", p.kind.c_str(),
                  p.index, p.parameter, p.step, p.tau, p.reference.lower, p.reference.upper, p.reference.s,
                  p.interpolated, p.same_active_set, p.valid, p.exact, p.iterations, p.errors.empty() ? 0.0 : p.errors.front(),
                  p.errors.empty() ? 0.0 : p.errors.back(), p.reason.c_str());
    out << b;
    if (!p.culprit.empty()) {
      std::snprintf(b, sizeof b, " [%s = %.3g]", p.culprit.c_str(), p.culprit_value);
      out << b;
    }
    if (!p.worst.empty()) out << " {" << p.worst << "}";
    out << "\n";
  }
  int valid_dense = 0, dense = 0, valid_off = 0, off = 0, exact = 0, refs = 0;
  for (const ThetaScanPoint& p : s.points) {
    if (p.kind == "dense") ++dense, valid_dense += p.valid;
    if (p.kind == "offset") ++off, valid_off += p.valid;
    if (p.kind == "reference") ++refs, exact += p.exact && p.valid;
  }
  std::snprintf(b, sizeof b, "summary: references exact %d/%d, dense valid %d/%d, offsets valid %d/%d\n", exact, refs,
                valid_dense, dense, valid_off, off);
  out << b;
}

void write_theta_scan_csv(const ThetaScan& s, std::ostream& out) {
  out << "kind,index,parameter,step,tau,lower,upper,s,interpolated,same_active_set,valid,exact,iterations,reason,culprit,"
         "culprit_value,worst,errors\n";
  char b[128];
  for (const ThetaScanPoint& p : s.points) {
    std::snprintf(b, sizeof b, "%.17g,%.17g", p.step, p.tau);
    out << p.kind << ',' << p.index << ',' << p.parameter << ',' << b << ',' << p.reference.lower << ','
        << p.reference.upper << ',';
    std::snprintf(b, sizeof b, "%.17g", p.reference.s);
    out << b << ',' << p.interpolated << ',' << p.same_active_set << ',' << p.valid << ',' << p.exact << ','
        << p.iterations << ",\"" << p.reason << "\",\"" << p.culprit << "\",";
    std::snprintf(b, sizeof b, "%.6g", p.culprit_value);
    out << b << ",\"" << p.worst << "\",";
    for (std::size_t k = 0; k < p.errors.size(); ++k) {
      std::snprintf(b, sizeof b, "%s%.3e", k ? ";" : "", p.errors[k]);
      out << b;
    }
    out << "\n";
  }
}

}  // namespace gnc::feedback_analysis
