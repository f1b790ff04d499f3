// Evaluation of the transcribed NLP (thesis Section 4.4, Appendix E) in double precision:
// objective f(z, p), constraints g(z, p) = (D, Psi, C) and the integrated state trajectory.
// Used offline by the solver and online by Algorithm 1 (G(z, p) through the templated dynamics).
#pragma once

#include <Eigen/Core>
#include <array>

#include "gnc/sensitivity/constraint_function.hpp"
#include "gnc/sensitivity/layout.hpp"
#include "gnc/sensitivity/rk4.hpp"

namespace gnc::sensitivity {

template <class Problem>
class Transcription : public ConstraintFunction {
 public:
  // The layout must be valid (Layout::validate) and match the problem's dimensions.
  Transcription(const Problem& problem, const Layout& layout) : pb_(problem), L_(layout) {}

  const Problem& problem() const { return pb_; }
  const Layout& layout() const { return L_; }

  double duration(const Eigen::VectorXd& z, const Eigen::VectorXd& p) const {
    return L_.free_duration ? z[L_.td()] : pb_.duration(p.data());
  }

  // Integrates arc k from its state node; calls visit(i, x_tilde_i) for every grid point i of
  // the arc including its end point, and returns the Lagrange quadrature of the arc (0 without
  // Quadrature: the states alone, bit for bit the same).
  template <bool Quadrature = true, class Visit>
  double integrate_arc(int k, const Eigen::VectorXd& z, const Eigen::VectorXd& p, Visit&& visit) const {
    std::array<double, kMaxDim> x, xn, u0, u1;
    for (int j = 0; j < L_.nx; ++j) x[j] = z[L_.x(k, j)];
    const double td = duration(z, p);
    double q = 0.0;
    for (int i = L_.nodes[k]; i < L_.nodes[k + 1]; ++i) {
      visit(i, x.data());
      for (int j = 0; j < L_.nu; ++j) {
        u0[j] = z[L_.u(i, j)];
        u1[j] = z[L_.u(i + 1, j)];
      }
      const double h = L_.tau[i + 1] - L_.tau[i];
      if constexpr (Quadrature) {
        double dq = 0.0;
        rk4_step(pb_, x.data(), u0.data(), u1.data(), p.data(), td, h, xn.data(), dq);
        q += dq;
      } else {
        rk4_state_step(pb_, x.data(), u0.data(), u1.data(), p.data(), td, h, xn.data());
      }
      x = xn;
    }
    visit(L_.nodes[k + 1], x.data());
    return q;
  }

  // g(z, p) in the ordering (E.7); the Lagrange quadrature is not integrated (g does not hold it).
  void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    g.resize(L_.ng());
    std::array<double, kMaxDim> u{}, c{}, xb{};
    for (int k = 0; k < L_.arcs(); ++k) {
      const bool last = k + 1 == L_.arcs();
      integrate_arc<false>(k, z, p, [&](int i, const double* xt) {
        if (i == L_.nodes[k + 1]) {
          for (int j = 0; j < L_.nx; ++j) g[L_.defect(k, j)] = xt[j] - z[L_.x(k + 1, j)];  // (E.4)
          if (!last) return;
        }
        if (L_.nc == 0) return;
        for (int j = 0; j < L_.nu; ++j) u[j] = z[L_.u(i, j)];
        pb_.path(xt, u.data(), p.data(), c.data());  // (E.5)
        for (int j = 0; j < pb_.nc; ++j) g[L_.path(i, j)] = c[j];  // pb_.nc == L_.nc
      });
    }
    std::array<double, kMaxDim> psi;
    for (int j = 0; j < L_.nx; ++j) xb[j] = z[L_.x(0, j)];
    pb_.initial(xb.data(), p.data(), psi.data());  // (E.6)
    for (int m = 0; m < L_.n_initial; ++m) g[L_.initial(m)] = psi[m];
    for (int j = 0; j < L_.nx; ++j) xb[j] = z[L_.x(L_.lx() - 1, j)];
    pb_.final(xb.data(), p.data(), psi.data());
    for (int m = 0; m < L_.n_final; ++m) g[L_.final(m)] = psi[m];
  }

  // f(z, p) = m(x(1), t_d, p) + sum of the arc quadratures of t_d l (5.1a).
  double objective(const Eigen::VectorXd& z, const Eigen::VectorXd& p) const {
    double f = 0.0;
    for (int k = 0; k < L_.arcs(); ++k) f += integrate_arc(k, z, p, [](int, const double*) {});
    std::array<double, kMaxDim> xf;
    for (int j = 0; j < L_.nx; ++j) xf[j] = z[L_.x(L_.lx() - 1, j)];
    return f + pb_.mayer(xf.data(), duration(z, p), p.data());
  }

  // The integrated states x_tilde (lu x nx): on each arc, the integration from its state node.
  Eigen::MatrixXd integrated_states(const Eigen::VectorXd& z, const Eigen::VectorXd& p) const {
    Eigen::MatrixXd X(L_.lu(), L_.nx);
    for (int k = 0; k < L_.arcs(); ++k)
      integrate_arc(k, z, p, [&](int i, const double* xt) {
        if (i == L_.nodes[k + 1] && k + 1 < L_.arcs()) return;  // next arc starts at its node
        for (int j = 0; j < L_.nx; ++j) X(i, j) = xt[j];
      });
    return X;
  }

  // Controls as an lu x nu matrix (U of E.1a).
  Eigen::MatrixXd controls(const Eigen::VectorXd& z) const {
    Eigen::MatrixXd U(L_.lu(), L_.nu);
    for (int i = 0; i < L_.lu(); ++i)
      for (int j = 0; j < L_.nu; ++j) U(i, j) = z[L_.u(i, j)];
    return U;
  }

 private:
  Problem pb_;
  Layout L_;
};

}  // namespace gnc::sensitivity
