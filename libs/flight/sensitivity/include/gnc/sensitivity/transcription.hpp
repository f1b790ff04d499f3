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
  // the arc including its end point, and returns the Lagrange quadrature of the arc.
  template <class Visit>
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
      double dq = 0.0;
      rk4_step(pb_, x.data(), u0.data(), u1.data(), p.data(), td, h, xn.data(), dq);
      q += dq;
      x = xn;
    }
    visit(L_.nodes[k + 1], x.data());
    return q;
  }

  // g(z, p) in the ordering (E.7). The states are integrated without the Lagrange quadrature
  // (g does not hold it; rk4_state_step: the same states bit for bit), and the path constraints
  // at grid point i come from the first stage of the step that starts there (same state and
  // control: the values path() gives, with the problem's work shared, rk4_state_step).
  void evaluate(const Eigen::VectorXd& z, const Eigen::VectorXd& p, Eigen::VectorXd& g) const override {
    g.resize(L_.ng());
    std::array<double, kMaxDim> x, xn, u0, u1, c{}, xb{};
    double* const c_out = L_.nc > 0 ? c.data() : nullptr;
    const double td = duration(z, p);
    for (int k = 0; k < L_.arcs(); ++k) {
      for (int j = 0; j < L_.nx; ++j) x[j] = z[L_.x(k, j)];
      for (int i = L_.nodes[k]; i < L_.nodes[k + 1]; ++i) {
        for (int j = 0; j < L_.nu; ++j) {
          u0[j] = z[L_.u(i, j)];
          u1[j] = z[L_.u(i + 1, j)];
        }
        rk4_state_step(pb_, x.data(), u0.data(), u1.data(), p.data(), td, L_.tau[i + 1] - L_.tau[i], xn.data(),
                       c_out);
        for (int j = 0; j < L_.nc; ++j) g[L_.path(i, j)] = c[j];  // (E.5); pb_.nc == L_.nc
        x = xn;
      }
      for (int j = 0; j < L_.nx; ++j) g[L_.defect(k, j)] = x[j] - z[L_.x(k + 1, j)];  // (E.4)
    }
    if (L_.nc > 0) {  // (E.5) at the last grid point: the end of the last arc
      const int i = L_.nodes[L_.arcs()];
      for (int j = 0; j < L_.nu; ++j) u0[j] = z[L_.u(i, j)];
      pb_.path(x.data(), u0.data(), p.data(), c.data());
      for (int j = 0; j < L_.nc; ++j) g[L_.path(i, j)] = c[j];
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
