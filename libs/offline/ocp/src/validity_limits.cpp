#include "gnc/ocp/validity_limits.hpp"

#include <cmath>
#include <limits>

namespace gnc::ocp {

ValidityLimits validity_limits(const KktPoint& k, const SensitivityAnalysis& s, double c_fraction) {
  const double inf = std::numeric_limits<double>::infinity();
  const sensitivity::SensitivityData& d = s.data;
  const int nz = static_cast<int>(k.z.size());
  const int np = static_cast<int>(k.p.size());
  const int ng = static_cast<int>(k.g.size());
  ValidityLimits v;
  v.lower = Eigen::VectorXd::Constant(np, -inf);
  v.upper = Eigen::VectorXd::Constant(np, inf);
  v.lower_cause.assign(np, -1);
  v.upper_cause.assign(np, -1);

  // One candidate: value (g < 0 of an inactive or mu > 0 of an active inequality) and its
  // derivative w.r.t. p_j; the crossing p^(m,j) = p0_j - value / derivative (5.33b, 5.35b)
  // bounds the interval from above if it lies above p0_j, else from below (5.34, 5.36).
  auto candidate = [&](int cause, double value, const Eigen::RowVectorXd& deriv) {
    for (int j = 0; j < np; ++j) {
      if (deriv[j] == 0.0 || !std::isfinite(deriv[j])) continue;
      const double pj = k.p[j] - value / deriv[j];
      if (pj >= k.p[j]) {
        if (pj < v.upper[j]) v.upper[j] = pj, v.upper_cause[j] = cause;
      } else if (pj > v.lower[j]) {
        v.lower[j] = pj, v.lower_cause[j] = cause;
      }
    }
  };

  std::vector<char> active_c(ng, 0), active_b(nz, 0);
  for (int m : d.active_constraints) active_c[m] = 1;
  for (const sensitivity::ActiveBound& b : d.active_bounds) active_b[b.variable] = 1;
  for (int m = k.n_eq; m < ng; ++m) {  // inactive path constraints (5.33)
    if (active_c[m]) continue;
    const Eigen::RowVectorXd dg = k.jac.row(m).head(nz) * d.dzdp + k.jac.row(m).tail(np);
    candidate(m, k.g[m], dg);
  }
  for (int i = 0; i < nz; ++i) {  // inactive variable bounds
    if (active_b[i]) continue;
    if (std::isfinite(k.z_upper[i])) candidate(ng + i, k.z[i] - k.z_upper[i], d.dzdp.row(i));
    if (std::isfinite(k.z_lower[i])) candidate(ng + i, k.z_lower[i] - k.z[i], -d.dzdp.row(i));
  }
  int a = 0;  // active inequalities through their multipliers (5.35)
  for (int m : d.active_constraints) {
    if (m >= k.n_eq) candidate(m, d.mu0[a], d.dmudp.row(a));
    ++a;
  }
  for (const sensitivity::ActiveBound& b : d.active_bounds) {
    candidate(ng + b.variable, d.mu0[a], d.dmudp.row(a));
    ++a;
  }

  v.delta_max = Eigen::VectorXd::Constant(np, inf);
  double wmin = inf;
  for (int j = 0; j < np; ++j) {
    v.delta_max[j] = std::fmin(std::fabs(v.lower[j] - k.p[j]), std::fabs(v.upper[j] - k.p[j]));  // (5.39)
    if (std::isfinite(v.delta_max[j])) wmin = std::fmin(wmin, 1.0 / v.delta_max[j]);
  }
  const double c = std::isfinite(wmin) ? c_fraction * wmin : 1.0;
  v.weights.resize(np);
  for (int j = 0; j < np; ++j) v.weights[j] = std::isfinite(v.delta_max[j]) ? 1.0 / v.delta_max[j] : c;  // (5.60)
  return v;
}

}  // namespace gnc::ocp
