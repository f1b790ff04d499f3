#include "gnc/feedback_law/reference_interpolation.hpp"

namespace gnc::feedback_law {

bool same_active_set(const sensitivity::SensitivityData& a, const sensitivity::SensitivityData& b) {
  if (a.active_constraints != b.active_constraints || a.active_bounds.size() != b.active_bounds.size()) return false;
  for (std::size_t i = 0; i < a.active_bounds.size(); ++i)
    if (a.active_bounds[i].variable != b.active_bounds[i].variable || a.active_bounds[i].upper != b.active_bounds[i].upper)
      return false;
  return true;
}

namespace {

template <class M>
void lerp(const M& a, const M& b, double s, M& out) {
  out.resize(a.rows(), a.cols());
  out = (1.0 - s) * a + s * b;  // (5.76)
}

}  // namespace

void interpolate_reference(const sensitivity::SensitivityData& a, const sensitivity::SensitivityData& b, double s,
                           sensitivity::SensitivityData& out) {
  lerp(a.z0, b.z0, s, out.z0);
  lerp(a.p0, b.p0, s, out.p0);
  lerp(a.dzdp, b.dzdp, s, out.dzdp);
  lerp(a.dzdq, b.dzdq, s, out.dzdq);
  lerp(a.mu0, b.mu0, s, out.mu0);
  lerp(a.dmudp, b.dmudp, s, out.dmudp);
  lerp(a.dmudq, b.dmudq, s, out.dmudq);
  out.active_constraints = a.active_constraints;
  out.active_bounds = a.active_bounds;
  out.activations.resize(a.activations.size());
  for (std::size_t i = 0; i < a.activations.size(); ++i) {  // (5.76) where b has the same one
    const bool same = i < b.activations.size() && b.activations[i].bound.variable == a.activations[i].bound.variable &&
                      b.activations[i].bound.upper == a.activations[i].bound.upper;
    out.activations[i].bound = a.activations[i].bound;
    lerp(a.activations[i].direction, same ? b.activations[i].direction : a.activations[i].direction, s,
         out.activations[i].direction);
  }
  out.n_eq = a.n_eq;
  out.z_lower = a.z_lower;
  out.z_upper = a.z_upper;
  out.n_controls = a.n_controls;
  out.nx = a.nx;
  out.defects_per_state = a.defects_per_state;
}

namespace {

// Linear interpolation of row `row` of m (columns on grid t) at tau; `k` is a hint that moves
// monotonically (the grid points are visited in ascending order).
double at(const std::vector<double>& t, const Eigen::MatrixXd& m, Eigen::Index row, double tau, std::size_t& k) {
  while (k + 2 < t.size() && t[k + 1] <= tau) ++k;
  while (k > 0 && t[k] > tau) --k;
  const double w = (tau - t[k]) / (t[k + 1] - t[k]);
  return (1.0 - w) * m(row, static_cast<Eigen::Index>(k)) + w * m(row, static_cast<Eigen::Index>(k + 1));
}

}  // namespace

void nominal_solution_at(const Catalog& c, double tau0, Eigen::VectorXd& z) {
  const sensitivity::Layout& L = c.layout;
  z.resize(L.nz());
  for (int j = 0; j < L.nu; ++j) {
    std::size_t k = 0;
    for (int i = 0; i < L.lu(); ++i)
      z[L.u(i, j)] = at(c.nominal_tau, c.nominal_u, j, tau0 + (1.0 - tau0) * L.tau[i], k);  // (5.68), (5.69a)
  }
  for (int j = 0; j < L.nx; ++j) {
    std::size_t k = 0;
    for (int n = 0; n < L.lx(); ++n)
      z[L.x(n, j)] = at(c.nominal_tau, c.nominal_x, j, tau0 + (1.0 - tau0) * L.tau[L.nodes[n]], k);  // (5.69b)
  }
  if (L.free_duration) z[L.td()] = c.nominal_duration * (1.0 - tau0);  // (5.70)
}

void reference_solution(const Catalog& c, int j, double s, double tau_r, Eigen::VectorXd& z, Eigen::VectorXd& n) {
  nominal_solution_at(c, tau_r, z);
  nominal_solution_at(c, c.references[j].tau, n);
  z += (1.0 - s) * (c.references[j].data.z0 - n);
  nominal_solution_at(c, c.references[j + 1].tau, n);
  z += s * (c.references[j + 1].data.z0 - n);
}

}  // namespace gnc::feedback_law
