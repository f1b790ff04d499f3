// Parametric sensitivity analysis of an NLP at a solution (thesis Section 5.2), built from the
// KKT system since Debian's Ipopt has no sIPOPT:
//  - active set: all equalities; an inequality g_m <= 0 (or a variable bound) is active when
//    g_m >= -constraint_tol or its multiplier >= multiplier_tol; active entries whose multiplier
//    is below multiplier_tol are counted as weakly active (degenerate, reported);
//  - KKT matrix (5.8) K = [H G_a^T; G_a 0], H the Hessian of L = f + mu_a^T g_a (5.5);
//  - dz/dp, dmu/dp from (5.10); dz/dq, dmu/dq for g_a - q = 0 (5.15, 5.16);
//  - df/dp (5.71).
// Errors (SensitivityError): KKT matrix singular, active gradients dependent (LICQ, 5.6b),
// reduced Hessian not positive definite (second-order condition, 4.65).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <stdexcept>

#include "gnc/sensitivity/sensitivity_data.hpp"

namespace gnc::ocp {

class SensitivityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Everything about a solution of NLP(p0) that the analysis needs (unscaled quantities).
struct KktPoint {
  Eigen::VectorXd z, p;
  Eigen::VectorXd g;        // ng
  Eigen::VectorXd grad_f;   // nz + np (w.r.t. z, then p)
  Eigen::MatrixXd jac;      // ng x (nz + np)
  Eigen::VectorXd lambda;   // constraint multipliers
  Eigen::VectorXd z_L, z_U; // bound multipliers
  Eigen::VectorXd z_lower, z_upper;
  // Hessian over (z, p) of f + lambda^T g for a given multiplier vector (size ng).
  std::function<Eigen::MatrixXd(const Eigen::VectorXd& lambda)> hessian;
  int n_eq = 0;
  int n_controls = 0;
  int nx = 0;
  int defects_per_state = 0;
};

struct ActiveSetOptions {
  double constraint_tol = 1e-7;
  double multiplier_tol = 1e-7;
  double singular_rcond = 1e-14;  // reciprocal condition estimate below which K is singular
  bool check_second_order = true;
};

struct SensitivityAnalysis {
  sensitivity::SensitivityData data;
  Eigen::VectorXd dfdp;   // (5.71)
  int weakly_active = 0;
  double kkt_rcond = 0.0;
};

SensitivityAnalysis analyse(const KktPoint& point, const ActiveSetOptions& options = {});

}  // namespace gnc::ocp
