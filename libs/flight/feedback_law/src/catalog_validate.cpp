#include <cmath>
#include <cstdio>
#include <utility>

#include "gnc/feedback_law/catalog.hpp"

namespace gnc::feedback_law {

namespace {

std::string fmt(const char* f, long a, long b = 0, long c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// "" if every entry is finite, else "NAME(i, j): not finite" (or NAME[i] for a vector) at the first one.
std::string non_finite(const std::string& name, const Eigen::MatrixXd& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) return name + fmt("(%ld, %ld): not a finite number", static_cast<long>(i), static_cast<long>(j));
  return {};
}
std::string non_finite(const std::string& name, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return name + fmt("[%ld]: not a finite number", static_cast<long>(i));
  return {};
}

// Every number of a reference finite; bounds may be infinite (unbounded) but not NaN, lower <= upper.
std::string check_numbers(const std::string& at, const Reference& r) {
  const sensitivity::SensitivityData& d = r.data;
  if (!std::isfinite(r.time)) return at + ".time: not a finite number";
  for (const auto& [name, v] : {std::pair<const char*, const Eigen::VectorXd*>{".z0", &d.z0}, {".p0", &d.p0},
                                {".z_offset", &d.z_offset}, {".mu0", &d.mu0}})
    if (const std::string e = non_finite(at + name, *v); !e.empty()) return e;
  for (const auto& [name, m] : {std::pair<const char*, const Eigen::MatrixXd*>{".dzdp", &d.dzdp}, {".dzdq", &d.dzdq},
                                {".dmudp", &d.dmudp}, {".dmudq", &d.dmudq}})
    if (const std::string e = non_finite(at + name, *m); !e.empty()) return e;
  for (Eigen::Index k = 0; k < d.z_lower.size() && k < d.z_upper.size(); ++k)
    if (std::isnan(d.z_lower[k]) || std::isnan(d.z_upper[k]) || !(d.z_lower[k] <= d.z_upper[k]))
      return at + fmt(".z_lower[%ld], z_upper[%ld]: must be numbers (or infinite) with lower <= upper", static_cast<long>(k),
                      static_cast<long>(k));
  for (std::size_t a = 0; a < d.active_bounds.size(); ++a)
    if (!std::isfinite(d.active_bounds[a].bound)) return at + fmt(".active_bounds[%ld].bound: not a finite number", static_cast<long>(a));
  for (std::size_t a = 0; a < d.activations.size(); ++a) {
    const std::string name = at + fmt(".activations[%ld]", static_cast<long>(a));
    if (!std::isfinite(d.activations[a].bound.bound)) return name + ".bound: not a finite number";
    if (const std::string e = non_finite(name + ".direction", d.activations[a].direction); !e.empty()) return e;
  }
  return {};
}

std::string check_reference(const Catalog& c, int i, bool multipliers) {
  const Reference& r = c.references[i];
  const sensitivity::SensitivityData& d = r.data;
  const long nz = c.nz(), np = c.np, na = d.na();
  const std::string at = fmt("references[%ld]", i);
  if (d.z0.size() != nz || d.z_offset.size() != nz || d.z_lower.size() != nz || d.z_upper.size() != nz)
    return at + fmt(": z0, z_offset, z_lower, z_upper must have nz = %ld entries", nz);
  if (d.p0.size() != np) return at + fmt(".p0: %ld entries, np = %ld", d.p0.size(), np);
  if (d.dzdp.rows() != nz || d.dzdp.cols() != np) return at + fmt(".dzdp: must be nz x np = %ld x %ld", nz, np);
  if (d.dzdq.rows() != nz || d.dzdq.cols() != na) return at + fmt(".dzdq: must be nz x na = %ld x %ld", nz, na);
  if (multipliers) {
    if (d.mu0.size() != na || d.dmudp.rows() != na || d.dmudp.cols() != np || d.dmudq.rows() != na ||
        d.dmudq.cols() != na)
      return at + fmt(": mu0, dmudp, dmudq must be na, na x np, na x na with na = %ld", na);
  } else if (d.mu0.size() || d.dmudp.size() || d.dmudq.size()) {
    return at + ": multiplier data present although references[0] has none";
  }
  const int ng = c.layout.ng();
  for (std::size_t a = 0; a < d.active_constraints.size(); ++a) {
    const int m = d.active_constraints[a];
    if (m < 0 || m >= ng || (a > 0 && m <= d.active_constraints[a - 1]))
      return at + fmt(".active_constraints[%ld] = %ld: must ascend inside [0, ng = %ld)", static_cast<long>(a), m, ng);
  }
  for (std::size_t a = 0; a < d.active_bounds.size(); ++a)
    if (d.active_bounds[a].variable < 0 || d.active_bounds[a].variable >= nz)
      return at + fmt(".active_bounds[%ld].variable = %ld outside [0, nz)", static_cast<long>(a), d.active_bounds[a].variable);
  for (std::size_t a = 0; a < d.activations.size(); ++a) {
    const sensitivity::BoundActivation& b = d.activations[a];
    const std::string name = at + fmt(".activations[%ld]", static_cast<long>(a));
    const int i = b.bound.variable;
    if (i < 0 || i >= nz) return name + fmt(".variable = %ld outside [0, nz)", i);
    if (b.direction.size() != nz) return name + fmt(".direction: %ld entries, nz = %ld", b.direction.size(), nz);
    if (b.direction[i] != (b.bound.upper ? 1.0 : -1.0)) return name + ".direction: its own entry must be +1 (upper) or -1 (lower)";
    if (b.bound.bound != (b.bound.upper ? d.z_upper[i] : d.z_lower[i])) return name + ".bound: not the variable's bound";
    for (const sensitivity::ActiveBound& ab : d.active_bounds)
      if (ab.variable == i) return name + ": the bound is active already";
  }
  if (d.n_eq != c.layout.n_eq()) return at + fmt(".n_eq = %ld, layout has %ld equalities", d.n_eq, c.layout.n_eq());
  if (d.n_controls != c.layout.n_controls() || d.nx != c.layout.nx || d.defects_per_state != c.layout.arcs())
    return at + ": n_controls, nx, defects_per_state do not match the layout";
  if (!(r.tau >= 0.0 && r.tau < 1.0)) return at + ".tau: must lie in [0, 1[";
  if (i > 0 && !(r.tau > c.references[i - 1].tau)) return at + ".tau: references must ascend in tau";
  return {};
}

}  // namespace

std::string check_numbers(const Catalog& c) {
  if (!std::isfinite(c.nominal_duration)) return "nominal_duration: not a finite number";
  if (const std::string e = non_finite("dense_p", c.dense_p); !e.empty()) return e;
  for (int i = 0; i < c.lp(); ++i)
    if (const std::string e = check_numbers(fmt("references[%ld]", i), c.references[i]); !e.empty()) return e;
  if (const std::string e = non_finite("nominal_u", c.nominal_u); !e.empty()) return e;
  return non_finite("nominal_x", c.nominal_x);
}

std::string validate(const Catalog& c) {
  const std::string structure = check_structure(c);
  return structure.empty() ? check_numbers(c) : structure;
}

std::string check_structure(const Catalog& c) {
  const std::string layout = c.layout.validate();
  if (!layout.empty()) return "layout: " + layout;
  if (c.np <= 0) return fmt("np = %ld: must be positive", c.np);
  if (!(c.nominal_duration > 0.0)) return "nominal_duration: must be positive";
  if (static_cast<int>(c.weights.size()) != c.np) return fmt("weights: %ld entries, np = %ld", static_cast<long>(c.weights.size()), c.np);
  for (std::size_t j = 0; j < c.weights.size(); ++j)
    if (!(c.weights[j] >= 0.0 && std::isfinite(c.weights[j]))) return fmt("weights[%ld]: must be finite and >= 0", static_cast<long>(j));
  const long nd = static_cast<long>(c.dense_tau.size());
  if (nd == 0) return "dense_tau: empty";
  for (long k = 0; k < nd; ++k)
    if (!(c.dense_tau[k] >= 0.0 && c.dense_tau[k] < 1.0) || (k > 0 && !(c.dense_tau[k] > c.dense_tau[k - 1])))
      return fmt("dense_tau[%ld]: must ascend strictly inside [0, 1[", k);
  if (c.dense_p.rows() != c.np || c.dense_p.cols() != nd) return fmt("dense_p: must be np x |dense_tau| = %ld x %ld", c.np, nd);
  if (c.references.empty()) return "references: empty";
  const bool multipliers = c.with_multipliers();
  std::size_t k = 0;
  for (int i = 0; i < c.lp(); ++i) {
    const std::string e = check_reference(c, i, multipliers);
    if (!e.empty()) return e;
    while (k < c.dense_tau.size() && c.dense_tau[k] < c.references[i].tau) ++k;
    if (k == c.dense_tau.size() || c.dense_tau[k] != c.references[i].tau)
      return fmt("references[%ld].tau: not a point of dense_tau (T_nom must be a subset of T_dense)", i);
    for (int j = 0; j < c.np; ++j)
      if (c.dense_p(j, static_cast<Eigen::Index>(k)) != c.references[i].data.p0[j])
        return fmt("dense_p(%ld, %ld) differs from references[%ld].p0: p0(tau) on T_dense must hold the reference parameters", j,
                   static_cast<long>(k), i);
  }
  const long nn = static_cast<long>(c.nominal_tau.size());
  if (nn == 0 && (c.nominal_u.size() || c.nominal_x.size())) return "nominal_u, nominal_x: given without nominal_tau";
  if (nn > 0) {
    if (nn < 2 || c.nominal_tau.front() != 0.0 || c.nominal_tau.back() != 1.0)
      return "nominal_tau: must run from 0 to 1 (at least 2 points)";
    for (long k = 1; k < nn; ++k)
      if (!(c.nominal_tau[k] > c.nominal_tau[k - 1])) return fmt("nominal_tau[%ld]: must ascend strictly", k);
    if (c.nominal_u.rows() != c.layout.nu || c.nominal_u.cols() != nn)
      return fmt("nominal_u: must be nu x |nominal_tau| = %ld x %ld", c.layout.nu, nn);
    if (c.nominal_x.rows() != c.layout.nx || c.nominal_x.cols() != nn)
      return fmt("nominal_x: must be nx x |nominal_tau| = %ld x %ld", c.layout.nx, nn);
  }
  return {};
}

}  // namespace gnc::feedback_law
