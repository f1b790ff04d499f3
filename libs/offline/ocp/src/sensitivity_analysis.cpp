#include "gnc/ocp/sensitivity_analysis.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <string>

namespace gnc::ocp {

namespace {

void check_sizes(const KktPoint& k) {
  const Eigen::Index nz = k.z.size(), nv = nz + k.p.size(), ng = k.g.size();
  if (k.grad_f.size() != nv || k.jac.rows() != ng || k.jac.cols() != nv || k.lambda.size() != ng ||
      k.z_L.size() != nz || k.z_U.size() != nz || k.z_lower.size() != nz || k.z_upper.size() != nz ||
      !k.hessian || k.n_eq > ng)
    throw SensitivityError("sensitivity analysis: inconsistent KKT point dimensions");
}

}  // namespace

SensitivityAnalysis analyse(const KktPoint& k, const ActiveSetOptions& o) {
  check_sizes(k);
  const int nz = static_cast<int>(k.z.size());
  const int np = static_cast<int>(k.p.size());
  const int ng = static_cast<int>(k.g.size());
  SensitivityAnalysis out;
  sensitivity::SensitivityData& d = out.data;

  // Active set.
  Eigen::VectorXd lambda_a = Eigen::VectorXd::Zero(ng);
  std::vector<double> mu;
  for (int m = 0; m < ng; ++m) {
    const bool eq = m < k.n_eq;
    const bool active = eq || k.g[m] >= -o.constraint_tol || k.lambda[m] >= o.multiplier_tol;
    if (!active) continue;
    if (!eq && k.lambda[m] < o.multiplier_tol) ++out.weakly_active;
    d.active_constraints.push_back(m);
    lambda_a[m] = k.lambda[m];
    mu.push_back(k.lambda[m]);
  }
  for (int i = 0; i < nz; ++i) {
    const bool has_u = std::isfinite(k.z_upper[i]);
    const bool has_l = std::isfinite(k.z_lower[i]);
    const bool up = has_u && (k.z_upper[i] - k.z[i] <= o.constraint_tol || k.z_U[i] >= o.multiplier_tol);
    const bool lo = !up && has_l && (k.z[i] - k.z_lower[i] <= o.constraint_tol || k.z_L[i] >= o.multiplier_tol);
    if (!up && !lo) continue;
    const double m = up ? k.z_U[i] : k.z_L[i];
    if (m < o.multiplier_tol) ++out.weakly_active;
    d.active_bounds.push_back({i, up, up ? k.z_upper[i] : k.z_lower[i]});
    mu.push_back(m);
  }
  const int na = d.na();
  if (na > nz)
    throw SensitivityError("sensitivity analysis: " + std::to_string(na) + " active constraints for " +
                           std::to_string(nz) + " variables (LICQ fails, 5.6b)");

  // G_a and its parameter derivative.
  Eigen::MatrixXd Ga = Eigen::MatrixXd::Zero(na, nz), Gp = Eigen::MatrixXd::Zero(na, np);
  int a = 0;
  for (int m : d.active_constraints) {
    Ga.row(a) = k.jac.row(m).head(nz);
    Gp.row(a) = k.jac.row(m).tail(np);
    ++a;
  }
  for (const sensitivity::ActiveBound& b : d.active_bounds) Ga(a++, b.variable) = b.upper ? 1.0 : -1.0;

  const Eigen::MatrixXd Hv = k.hessian(lambda_a);  // Hessian of (5.5) over (z, p)
  const Eigen::MatrixXd H = Hv.topLeftCorner(nz, nz);
  const Eigen::MatrixXd Hzp = Hv.topRightCorner(nz, np);

  // LICQ and second-order sufficient condition on the null space Z of G_a.
  Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(nz, nz);
  if (na > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ga.transpose());
    const int rank = static_cast<int>(qr.rank());
    if (rank < na)
      throw SensitivityError("sensitivity analysis: active constraint gradients are linearly dependent (rank " +
                             std::to_string(rank) + " < " + std::to_string(na) + ", LICQ fails, 5.6b)");
    if (o.check_second_order && nz > na) {
      const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(nz, nz);
      Z = Q.rightCols(nz - na);
    }
  }
  if (o.check_second_order && nz > na) {
    const Eigen::MatrixXd R = Z.transpose() * H * Z;
    Eigen::LLT<Eigen::MatrixXd> llt(R);
    if (llt.info() != Eigen::Success) {
      const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(R, Eigen::EigenvaluesOnly).eigenvalues()[0];
      throw SensitivityError("sensitivity analysis: second-order sufficient condition fails, reduced Hessian "
                             "not positive definite (smallest eigenvalue " + std::to_string(lmin) + ")");
    }
  }

  // KKT matrix (5.8).
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nz + na, nz + na);
  K.topLeftCorner(nz, nz) = H;
  K.topRightCorner(nz, na) = Ga.transpose();
  K.bottomLeftCorner(na, nz) = Ga;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
  out.kkt_rcond = lu.rcond();
  if (!(out.kkt_rcond >= o.singular_rcond))
    throw SensitivityError("sensitivity analysis: KKT matrix (5.8) is singular (reciprocal condition " +
                           std::to_string(out.kkt_rcond) + ")");

  Eigen::MatrixXd rhs(nz + na, np);  // (5.9)
  rhs << Hzp, Gp;
  const Eigen::MatrixXd Sp = lu.solve(-rhs);  // (5.10)
  Eigen::MatrixXd rq = Eigen::MatrixXd::Zero(nz + na, na);
  rq.bottomRows(na).setIdentity();
  const Eigen::MatrixXd Sq = lu.solve(rq);  // (5.16): G_a dz/dq = I

  d.z0 = k.z;
  d.p0 = k.p;
  d.dzdp = Sp.topRows(nz);
  d.dmudp = Sp.bottomRows(na);
  d.dzdq = Sq.topRows(nz);
  d.dmudq = Sq.bottomRows(na);
  d.z_offset = d.z0 - d.dzdp * d.p0;  // (5.13b)
  d.mu0 = Eigen::Map<const Eigen::VectorXd>(mu.data(), na);
  d.n_eq = k.n_eq;
  d.z_lower = k.z_lower;
  d.z_upper = k.z_upper;
  d.n_controls = k.n_controls;
  d.nx = k.nx;
  d.defects_per_state = k.defects_per_state;
  out.dfdp = (k.grad_f.head(nz).transpose() * d.dzdp).transpose() + k.grad_f.tail(np);  // (5.71)
  return out;
}

}  // namespace gnc::ocp
