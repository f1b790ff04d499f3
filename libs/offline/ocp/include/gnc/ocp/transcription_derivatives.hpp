// Exact first and second derivatives of the transcribed NLP (thesis Section 4.4, Appendix E)
// with respect to v = (z, p), by forward-mode AD (gnc/ocp/dual.hpp) of each RK4 step and
// boundary function, assembled by the chain rule along every shooting arc:
//  - forward pass: state sensitivities S = dx_tilde/da for the arc variables a = (x_k, u on the
//    arc, t_d, p), giving the constraint Jacobian and objective gradient;
//  - backward (adjoint) pass for the Hessian of sigma f + lambda^T g:
//    H_a = sum_steps J_s^T Hess_y(psi_s) J_s with psi_s = lambda_bar^T x_next + sigma q + lambda_c^T c,
//    lambda_bar <- grad_x psi_s (second-order adjoint).
// Results are dense over v (the problems here have up to about a thousand variables); the
// structural sparsity patterns (which entries can be non-zero) are given separately.
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "gnc/ocp/dual.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::ocp {

struct FirstOrder {
  double f = 0.0;
  Eigen::VectorXd g;       // ng
  Eigen::VectorXd grad_f;  // nv = nz + np
  Eigen::MatrixXd jac;     // ng x nv
};

using Pattern = std::vector<std::pair<int, int>>;  // (row, column) entries

template <class Problem>
class TranscriptionDerivatives {
 public:
  using Layout = sensitivity::Layout;

  explicit TranscriptionDerivatives(const sensitivity::Transcription<Problem>& tr)
      : pb_(tr.problem()), L_(tr.layout()), nz_(L_.nz()), np_(tr.problem().np) {}

  int nz() const { return nz_; }
  int np() const { return np_; }
  int nv() const { return nz_ + np_; }

  void first_order(const Eigen::VectorXd& z, const Eigen::VectorXd& p, FirstOrder& out) const {
    out.f = 0.0;
    out.g = Eigen::VectorXd::Zero(L_.ng());
    out.grad_f = Eigen::VectorXd::Zero(nv());
    out.jac = Eigen::MatrixXd::Zero(L_.ng(), nv());
    for (int k = 0; k < L_.arcs(); ++k) arc_first_order(k, z, p, out);
    boundary_first_order(z, p, out);
  }

  // Full symmetric Hessian over v of sigma f(z, p) + lambda^T g(z, p).
  Eigen::MatrixXd hessian(const Eigen::VectorXd& z, const Eigen::VectorXd& p, double sigma,
                          const Eigen::VectorXd& lambda) const {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv(), nv());
    for (int k = 0; k < L_.arcs(); ++k) arc_hessian(k, z, p, sigma, lambda, H);
    boundary_hessian(z, p, sigma, lambda, H);
    return H;
  }

  // Structural non-zeros of the constraint Jacobian with respect to z.
  Pattern jacobian_pattern() const {
    Pattern pat;
    for (int k = 0; k < L_.arcs(); ++k) {
      const std::vector<int> a = arc_z_indices(k, L_.nodes[k + 1]);
      for (int j = 0; j < L_.nx; ++j) {
        for (int c : a) pat.emplace_back(L_.defect(k, j), c);
        pat.emplace_back(L_.defect(k, j), L_.x(k + 1, j));
      }
      const bool last = k + 1 == L_.arcs();
      for (int i = L_.nodes[k]; i < L_.nodes[k + 1] + (last ? 1 : 0); ++i) {
        const std::vector<int> ai = arc_z_indices(k, i);
        for (int j = 0; j < L_.nc; ++j)
          for (int c : ai) pat.emplace_back(L_.path(i, j), c);
      }
    }
    for (int m = 0; m < L_.n_initial; ++m)
      for (int j = 0; j < L_.nx; ++j) pat.emplace_back(L_.initial(m), L_.x(0, j));
    for (int m = 0; m < L_.n_final; ++m)
      for (int j = 0; j < L_.nx; ++j) pat.emplace_back(L_.final(m), L_.x(L_.lx() - 1, j));
    return pat;
  }

  // Structural non-zeros of the Lagrangian Hessian with respect to z, lower triangle.
  Pattern hessian_pattern() const {
    std::vector<char> mark(static_cast<size_t>(nz_) * nz_, 0);
    auto block = [&](const std::vector<int>& idx) {
      for (int r : idx)
        for (int c : idx)
          if (r >= c) mark[static_cast<size_t>(r) * nz_ + c] = 1;
    };
    for (int k = 0; k < L_.arcs(); ++k) block(arc_z_indices(k, L_.nodes[k + 1]));
    std::vector<int> first, last;
    for (int j = 0; j < L_.nx; ++j) {
      first.push_back(L_.x(0, j));
      last.push_back(L_.x(L_.lx() - 1, j));
    }
    if (L_.free_duration) last.push_back(L_.td());
    block(first);
    block(last);
    Pattern pat;
    for (int r = 0; r < nz_; ++r)
      for (int c = 0; c <= r; ++c)
        if (mark[static_cast<size_t>(r) * nz_ + c]) pat.emplace_back(r, c);
    return pat;
  }

 private:
  // Local variables of arc k: a = (x_k, u at grid points nodes[k]..nodes[k+1], t_d, p).
  int arc_points(int k) const { return L_.nodes[k + 1] - L_.nodes[k] + 1; }
  int arc_na(int k) const { return L_.nx + L_.nu * arc_points(k) + 1 + np_; }
  int a_u(int t, int j) const { return L_.nx + t * L_.nu + j; }
  int a_td(int k) const { return L_.nx + L_.nu * arc_points(k); }

  // Map of arc variables to v = (z, p); -1 for t_d when the duration is fixed.
  std::vector<int> arc_map(int k) const {
    std::vector<int> m(arc_na(k));
    for (int j = 0; j < L_.nx; ++j) m[j] = L_.x(k, j);
    for (int t = 0; t < arc_points(k); ++t)
      for (int j = 0; j < L_.nu; ++j) m[a_u(t, j)] = L_.u(L_.nodes[k] + t, j);
    m[a_td(k)] = L_.free_duration ? L_.td() : -1;
    for (int j = 0; j < np_; ++j) m[a_td(k) + 1 + j] = nz_ + j;
    return m;
  }

  // z indices the integrated state at grid point i of arc k (and the controls there) depend on.
  std::vector<int> arc_z_indices(int k, int i) const {
    std::vector<int> idx;
    for (int j = 0; j < L_.nx; ++j) idx.push_back(L_.x(k, j));
    for (int t = L_.nodes[k]; t <= i; ++t)
      for (int j = 0; j < L_.nu; ++j) idx.push_back(L_.u(t, j));
    if (L_.free_duration && i > L_.nodes[k]) idx.push_back(L_.td());
    return idx;
  }

  // Step variables y = (x, u0, u1, t_d, p).
  int ny() const { return L_.nx + 2 * L_.nu + 1 + np_; }
  int y_u0() const { return L_.nx; }
  int y_u1() const { return L_.nx + L_.nu; }
  int y_td() const { return L_.nx + 2 * L_.nu; }
  int y_p() const { return L_.nx + 2 * L_.nu + 1; }

  // dy/da for step t of arc k given the state sensitivity S (nx x na).
  Eigen::MatrixXd step_jacobian(int k, int t, const Eigen::MatrixXd& S) const {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(ny(), arc_na(k));
    J.topRows(L_.nx) = S;
    const int t1 = t + 1 < arc_points(k) ? t + 1 : t;
    for (int j = 0; j < L_.nu; ++j) {
      J(y_u0() + j, a_u(t, j)) = 1.0;
      J(y_u1() + j, a_u(t1, j)) = 1.0;
    }
    J(y_td(), a_td(k)) = 1.0;
    for (int j = 0; j < np_; ++j) J(y_p() + j, a_td(k) + 1 + j) = 1.0;
    return J;
  }

  // Values of y for step t of arc k at state x.
  Eigen::VectorXd step_values(int k, int t, const Eigen::VectorXd& x, const Eigen::VectorXd& z,
                              const Eigen::VectorXd& p) const {
    Eigen::VectorXd y(ny());
    y.head(L_.nx) = x;
    const int i = L_.nodes[k] + t;
    const int i1 = t + 1 < arc_points(k) ? i + 1 : i;
    for (int j = 0; j < L_.nu; ++j) {
      y[y_u0() + j] = z[L_.u(i, j)];
      y[y_u1() + j] = z[L_.u(i1, j)];
    }
    y[y_td()] = L_.free_duration ? z[L_.td()] : 0.0;
    y.tail(np_) = p;
    return y;
  }

  template <class T>
  std::vector<T> seed(const Eigen::VectorXd& y) const {
    std::vector<T> d(y.size());
    for (int i = 0; i < y.size(); ++i) d[i] = T::variable(y[i], i, static_cast<int>(y.size()));
    return d;
  }

  template <class T>
  T duration(const std::vector<T>& y) const {
    return L_.free_duration ? y[y_td()] : pb_.template duration<T>(&y[y_p()]);
  }

  template <class T>
  void step(const std::vector<T>& y, double h, std::array<T, sensitivity::kMaxDim>& xn, T& dq) const {
    sensitivity::rk4_step(pb_, &y[0], &y[y_u0()], &y[y_u1()], &y[y_p()], duration(y), h, xn.data(), dq);
  }

  bool has_path(int k, int i) const {
    return L_.nc > 0 && (i < L_.nodes[k + 1] || k + 1 == L_.arcs());
  }

  void arc_first_order(int k, const Eigen::VectorXd& z, const Eigen::VectorXd& p, FirstOrder& out) const {
    using D = typename DualsFor<Problem>::First;
    const std::vector<int> map = arc_map(k);
    const int na = arc_na(k);
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(L_.nx, na);
    S.leftCols(L_.nx).setIdentity();
    Eigen::VectorXd x(L_.nx);
    for (int j = 0; j < L_.nx; ++j) x[j] = z[L_.x(k, j)];
    Eigen::VectorXd qgrad = Eigen::VectorXd::Zero(na);
    Eigen::MatrixXd Fy(L_.nx, ny());
    std::array<D, sensitivity::kMaxDim> xn, c;
    for (int t = 0; t < arc_points(k); ++t) {
      const int i = L_.nodes[k] + t;
      const Eigen::MatrixXd J = step_jacobian(k, t, S);
      const std::vector<D> y = seed<D>(step_values(k, t, x, z, p));
      if (has_path(k, i)) {
        pb_.path(&y[0], &y[y_u0()], &y[y_p()], c.data());  // (E.5)
        for (int j = 0; j < L_.nc; ++j) {
          out.g[L_.path(i, j)] = c[j].v;
          scatter_row(out.jac, L_.path(i, j), grad(c[j], ny()).transpose() * J, map);
        }
      }
      if (t + 1 == arc_points(k)) break;
      D dq;
      step(y, L_.tau[i + 1] - L_.tau[i], xn, dq);
      for (int j = 0; j < L_.nx; ++j) {
        Fy.row(j) = grad(xn[j], ny()).transpose();
        x[j] = xn[j].v;
      }
      S = Fy * J;
      qgrad += J.transpose() * grad(dq, ny());
      out.f += dq.v;
    }
    for (int j = 0; j < L_.nx; ++j) {  // (E.4)
      out.g[L_.defect(k, j)] = x[j] - z[L_.x(k + 1, j)];
      scatter_row(out.jac, L_.defect(k, j), S.row(j), map);
      out.jac(L_.defect(k, j), L_.x(k + 1, j)) -= 1.0;
    }
    for (int a = 0; a < na; ++a)
      if (map[a] >= 0) out.grad_f[map[a]] += qgrad[a];
  }

  void arc_hessian(int k, const Eigen::VectorXd& z, const Eigen::VectorXd& p, double sigma,
                   const Eigen::VectorXd& lambda, Eigen::MatrixXd& H) const {
    using D1 = typename DualsFor<Problem>::First;
    using D2 = typename DualsFor<Problem>::Second;
    const std::vector<int> map = arc_map(k);
    const int na = arc_na(k);
    const int np_pts = arc_points(k);
    // Forward pass: states and step Jacobians.
    std::vector<Eigen::VectorXd> xs(np_pts);
    std::vector<Eigen::MatrixXd> Js(np_pts);
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(L_.nx, na);
    S.leftCols(L_.nx).setIdentity();
    Eigen::VectorXd x(L_.nx);
    for (int j = 0; j < L_.nx; ++j) x[j] = z[L_.x(k, j)];
    Eigen::MatrixXd Fy(L_.nx, ny());
    std::array<D1, sensitivity::kMaxDim> xn1;
    for (int t = 0; t < np_pts; ++t) {
      xs[t] = x;
      Js[t] = step_jacobian(k, t, S);
      if (t + 1 == np_pts) break;
      const int i = L_.nodes[k] + t;
      const std::vector<D1> y = seed<D1>(step_values(k, t, x, z, p));
      D1 dq;
      step(y, L_.tau[i + 1] - L_.tau[i], xn1, dq);
      for (int j = 0; j < L_.nx; ++j) {
        Fy.row(j) = grad(xn1[j], ny()).transpose();
        x[j] = xn1[j].v;
      }
      S = Fy * Js[t];
    }
    // Backward pass.
    Eigen::MatrixXd Ha = Eigen::MatrixXd::Zero(na, na);
    Eigen::VectorXd lbar(L_.nx);
    for (int j = 0; j < L_.nx; ++j) lbar[j] = lambda[L_.defect(k, j)];
    std::array<D2, sensitivity::kMaxDim> xn, c;
    for (int t = np_pts - 1; t >= 0; --t) {
      const int i = L_.nodes[k] + t;
      const std::vector<D2> y = seed<D2>(step_values(k, t, xs[t], z, p));
      D2 psi(0.0);
      if (t + 1 < np_pts) {
        D2 dq;
        step(y, L_.tau[i + 1] - L_.tau[i], xn, dq);
        psi = dq * sigma;
        for (int j = 0; j < L_.nx; ++j) psi = psi + xn[j] * lbar[j];
      }
      if (has_path(k, i)) {
        pb_.path(&y[0], &y[y_u0()], &y[y_p()], c.data());
        for (int j = 0; j < L_.nc; ++j) psi = psi + c[j] * lambda[L_.path(i, j)];
      }
      const bool end = t + 1 == np_pts;  // end point: only the path constraints there
      if (psi.constant()) {
        if (!end) lbar.setZero();
        continue;
      }
      if constexpr (D2::kFixed)
        Ha.noalias() += Js[t].transpose() * (psi.H.topLeftCorner(ny(), ny()) * Js[t]);
      else
        Ha.noalias() += Js[t].transpose() * (psi.H * Js[t]);
      if (end)
        lbar += psi.g.head(L_.nx);
      else
        lbar = psi.g.head(L_.nx);
    }
    for (int r = 0; r < na; ++r) {
      if (map[r] < 0) continue;
      for (int c2 = 0; c2 < na; ++c2)
        if (map[c2] >= 0) H(map[r], map[c2]) += Ha(r, c2);
    }
  }

  // Boundary functions: psi_s on (x_0, p), psi_f on (x_N, p), Mayer term on (x_N, t_d, p).
  std::vector<int> boundary_map(int node, bool with_td) const {
    std::vector<int> m;
    for (int j = 0; j < L_.nx; ++j) m.push_back(L_.x(node, j));
    if (with_td) m.push_back(L_.free_duration ? L_.td() : -1);
    for (int j = 0; j < np_; ++j) m.push_back(nz_ + j);
    return m;
  }
  Eigen::VectorXd boundary_values(const std::vector<int>& map, const Eigen::VectorXd& z,
                                  const Eigen::VectorXd& p) const {
    Eigen::VectorXd y(map.size());
    for (size_t i = 0; i < map.size(); ++i)
      y[i] = map[i] < 0 ? 0.0 : (map[i] < nz_ ? z[map[i]] : p[map[i] - nz_]);
    return y;
  }

  template <class T>
  T mayer(const std::vector<T>& y) const {
    const T* pp = &y[L_.nx + 1];
    const T td = L_.free_duration ? y[L_.nx] : pb_.template duration<T>(pp);
    return pb_.mayer(&y[0], td, pp);
  }

  void boundary_first_order(const Eigen::VectorXd& z, const Eigen::VectorXd& p, FirstOrder& out) const {
    using D = typename DualsFor<Problem>::First;
    std::array<D, sensitivity::kMaxDim> psi;
    const int last = L_.lx() - 1;
    {
      const std::vector<int> map = boundary_map(0, false);
      const std::vector<D> y = seed<D>(boundary_values(map, z, p));
      pb_.initial(&y[0], &y[L_.nx], psi.data());  // (E.6)
      for (int m = 0; m < L_.n_initial; ++m) {
        out.g[L_.initial(m)] = psi[m].v;
        scatter_row(out.jac, L_.initial(m), grad(psi[m], static_cast<int>(map.size())).transpose(), map);
      }
    }
    {
      const std::vector<int> map = boundary_map(last, false);
      const std::vector<D> y = seed<D>(boundary_values(map, z, p));
      pb_.final(&y[0], &y[L_.nx], psi.data());
      for (int m = 0; m < L_.n_final; ++m) {
        out.g[L_.final(m)] = psi[m].v;
        scatter_row(out.jac, L_.final(m), grad(psi[m], static_cast<int>(map.size())).transpose(), map);
      }
    }
    {
      const std::vector<int> map = boundary_map(last, true);
      const std::vector<D> y = seed<D>(boundary_values(map, z, p));
      const D m = mayer(y);
      out.f += m.v;
      const Eigen::VectorXd gm = grad(m, static_cast<int>(map.size()));
      for (size_t i = 0; i < map.size(); ++i)
        if (map[i] >= 0) out.grad_f[map[i]] += gm[i];
    }
  }

  void boundary_hessian(const Eigen::VectorXd& z, const Eigen::VectorXd& p, double sigma,
                        const Eigen::VectorXd& lambda, Eigen::MatrixXd& H) const {
    using D = typename DualsFor<Problem>::Second;
    std::array<D, sensitivity::kMaxDim> psi;
    const int last = L_.lx() - 1;
    auto add = [&](const std::vector<int>& map, const D& s) {
      if (s.constant()) return;
      for (size_t r = 0; r < map.size(); ++r)
        for (size_t c = 0; c < map.size(); ++c)
          if (map[r] >= 0 && map[c] >= 0) H(map[r], map[c]) += s.H(r, c);
    };
    {
      const std::vector<int> map = boundary_map(0, false);
      const std::vector<D> y = seed<D>(boundary_values(map, z, p));
      pb_.initial(&y[0], &y[L_.nx], psi.data());
      D s(0.0);
      for (int m = 0; m < L_.n_initial; ++m) s = s + psi[m] * lambda[L_.initial(m)];
      add(map, s);
    }
    {
      const std::vector<int> map = boundary_map(last, false);
      const std::vector<D> y = seed<D>(boundary_values(map, z, p));
      pb_.final(&y[0], &y[L_.nx], psi.data());
      D s(0.0);
      for (int m = 0; m < L_.n_final; ++m) s = s + psi[m] * lambda[L_.final(m)];
      add(map, s);
    }
    {
      const std::vector<int> map = boundary_map(last, true);
      const std::vector<D> y = seed<D>(boundary_values(map, z, p));
      add(map, mayer(y) * sigma);
    }
  }

  // Gradient of d over its first n local variables (a constant has none stored).
  template <bool S, int N>
  static Eigen::VectorXd grad(const ad::Dual<S, N>& d, int n) {
    if (d.constant()) return Eigen::VectorXd::Zero(n);
    if constexpr (N == Eigen::Dynamic) return d.g;
    else return d.g.head(n);
  }

  template <class Row>
  static void scatter_row(Eigen::MatrixXd& jac, int row, const Row& values, const std::vector<int>& map) {
    for (int a = 0; a < static_cast<int>(map.size()); ++a)
      if (map[a] >= 0) jac(row, map[a]) += values(a);
  }

  Problem pb_;
  Layout L_;
  int nz_;
  int np_;
};

}  // namespace gnc::ocp
