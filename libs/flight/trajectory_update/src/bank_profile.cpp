#include "gnc/trajectory_update/bank_profile.hpp"

#include <cmath>

#include <Eigen/LU>

#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/constants.hpp"

namespace gnc::trajectory_update {

namespace {
Eigen::Vector2d clamped(Eigen::Vector2d q, double lo, double hi) {
  for (int i = 0; i < 2; ++i) q[i] = std::fmin(hi, std::fmax(lo, q[i]));
  return q;
}
}  // namespace

void append_sample(msg::ReferenceTrajectory& ref, double t, double e, double drag, double lift,
                   const models::StateVector<double>& x, double bank) {
  ref.time_s.push_back(t);
  ref.energy_jkg.push_back(e);
  ref.drag_mps2.push_back(drag);
  ref.lod_vertical.push_back(lift / drag * std::cos(bank));
  ref.altitude_m.push_back(x[0]);
  ref.longitude_rad.push_back(x[1]);
  ref.latitude_rad.push_back(x[2]);
  ref.velocity_mps.push_back(x[3]);
  ref.flight_path_rad.push_back(x[4]);
  ref.heading_rad.push_back(x[5]);
  ref.bank_rad.push_back(guidance::wrap_angle(bank));
}

BankProfileFit fit_bank_profile(const BankResidual& residual, Eigen::Vector2d p, double lo, double hi,
                                int max_iterations, double tolerance, const Eigen::Vector2d& weight) {
  BankProfileFit fit;
  Eigen::Vector2d raw = residual(p), r = weight.cwiseProduct(raw);  // r: weighted
  double lambda = 1e-3;
  const double h = 0.2 * models::kDegToRad;
  for (fit.iterations = 0; fit.iterations < max_iterations && raw.norm() > tolerance; ++fit.iterations) {
    Eigen::Matrix2d J;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d q = p;
      q[i] += (q[i] + h > hi) ? -h : h;
      J.col(i) = (weight.cwiseProduct(residual(q)) - r) / (q[i] - p[i]);
    }
    // Active set: a parameter at its bound whose descent direction points out of [lo, hi] is
    // held there and the step is taken in the other one alone (the clamped full step would
    // mostly be refused, and the fit would creep along the bound).
    const Eigen::Vector2d g = J.transpose() * r;  // gradient of |r|^2 / 2
    Eigen::Vector2d free(1.0, 1.0);
    for (int i = 0; i < 2; ++i)
      if ((p[i] <= lo && g[i] > 0.0) || (p[i] >= hi && g[i] < 0.0)) free[i] = 0.0;
    if (free.isZero()) break;  // a corner of the box that no descent leaves
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix2d A = J.transpose() * J;
      A.diagonal() *= 1.0 + lambda;  // Marquardt's scaling
      Eigen::Vector2d step;
      if (free.sum() == 2.0) {
        step = -A.inverse() * g;
      } else {
        const int i = free[0] == 1.0 ? 0 : 1;
        step = Eigen::Vector2d::Zero();
        step[i] = -g[i] / A(i, i);
      }
      const Eigen::Vector2d pn = clamped(p + step, lo, hi);
      const Eigen::Vector2d rawn = residual(pn), rn = weight.cwiseProduct(rawn);
      if (rn.norm() < r.norm()) {
        p = pn, r = rn, raw = rawn, lambda = std::fmax(lambda / 10, 1e-9), improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  fit.p = p;
  fit.r = raw;
  return fit;
}

}  // namespace gnc::trajectory_update
