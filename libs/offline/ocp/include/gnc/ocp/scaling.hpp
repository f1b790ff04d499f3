// Automatic NLP scaling from the start value, thesis Appendix F: one factor per state
// dimension a_x(j) = min_i r / |x(i,j)| (F.4, F.5), per control dimension likewise, per path
// constraint b_c(j) = min_i r / |c(i,j)| (F.7, F.8), defects of state j scaled by a_x(j),
// alpha = r / |f(z)| (F.9). Decisions: a dimension whose start values are all zero gets factor
// 1; a free duration gets r / |t_d|; boundary conditions psi_s / psi_f get the state factors
// when they have nx components (one per state, as in the rocket car and the entry problem),
// otherwise 1.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "gnc/sensitivity/transcription.hpp"

namespace gnc::ocp {

struct Scaling {
  double alpha = 1.0;
  Eigen::VectorXd a;  // variables (F.1a)
  Eigen::VectorXd b;  // constraints (F.1c)
};

inline double scale_factor(double r, double max_abs) { return max_abs > 0.0 ? r / max_abs : 1.0; }

template <class Problem>
Scaling compute_scaling(const sensitivity::Transcription<Problem>& tr, const Eigen::VectorXd& z,
                        const Eigen::VectorXd& p, double r) {
  const sensitivity::Layout& L = tr.layout();
  Scaling s;
  s.a = Eigen::VectorXd::Ones(L.nz());
  s.b = Eigen::VectorXd::Ones(L.ng());
  Eigen::VectorXd ax(L.nx);
  for (int j = 0; j < L.nx; ++j) {
    double mx = 0.0;
    for (int k = 0; k < L.lx(); ++k) mx = std::fmax(mx, std::fabs(z[L.x(k, j)]));
    ax[j] = scale_factor(r, mx);  // (F.4)
    for (int k = 0; k < L.lx(); ++k) s.a[L.x(k, j)] = ax[j];
    for (int k = 0; k < L.arcs(); ++k) s.b[L.defect(k, j)] = ax[j];
  }
  for (int j = 0; j < L.nu; ++j) {
    double mx = 0.0;
    for (int i = 0; i < L.lu(); ++i) mx = std::fmax(mx, std::fabs(z[L.u(i, j)]));
    for (int i = 0; i < L.lu(); ++i) s.a[L.u(i, j)] = scale_factor(r, mx);
  }
  if (L.free_duration) s.a[L.td()] = scale_factor(r, std::fabs(z[L.td()]));
  if (L.n_initial == L.nx)
    for (int m = 0; m < L.n_initial; ++m) s.b[L.initial(m)] = ax[m];
  if (L.n_final == L.nx)
    for (int m = 0; m < L.n_final; ++m) s.b[L.final(m)] = ax[m];
  Eigen::VectorXd g;
  tr.evaluate(z, p, g);
  for (int j = 0; j < L.nc; ++j) {
    double mx = 0.0;
    for (int i = 0; i < L.lu(); ++i) mx = std::fmax(mx, std::fabs(g[L.path(i, j)]));
    for (int i = 0; i < L.lu(); ++i) s.b[L.path(i, j)] = scale_factor(r, mx);  // (F.7)
  }
  s.alpha = scale_factor(r, std::fabs(tr.objective(z, p)));  // (F.9)
  return s;
}

}  // namespace gnc::ocp
