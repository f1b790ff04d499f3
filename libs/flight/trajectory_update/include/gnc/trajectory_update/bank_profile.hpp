// The pieces the bank-profile designs share (the predictor-corrector here, the fixed reference
// design of trajectory_update.mode fixed in nodes/reference_design.hpp): a flight of a linear
// bank profile |sigma|(E) = sigma_0 + (sigma_f - sigma_0) (E_0 - E) / (E_0 - E_f), its samples,
// and the fit of (sigma_0, sigma_f) to the target (docs/reference_design.md,
// docs/predictor_corrector.md).
#pragma once

#include <functional>

#include <Eigen/Core>

#include "gnc/guidance/miss_distance.hpp"
#include "gnc/models/state.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::trajectory_update {

// One flight of a bank profile down to the stop energy E_f (or the altitude floor, or the time
// limit).
struct DesignFlight {
  guidance::Miss miss;                 // at E_f, interpolated linearly in energy
  double terminal_velocity_mps = 0.0;  // m/s, at E_f
  bool reached_energy = false;         // false: stopped by the altitude floor or the time limit
  msg::ReferenceTrajectory samples;    // when recorded: strictly decreasing energy
};

// Appends one sample to a reference: time, energy, drag, vertical L/D = (L/D) cos(bank), the six
// states of x and the bank wrapped to (-pi, pi].
void append_sample(msg::ReferenceTrajectory& ref, double time_s, double energy_jkg, double drag_mps2,
                   double lift_mps2, const models::StateVector<double>& x, double bank_rad);

// Levenberg-Marquardt on the two bank parameters p = (sigma_0, sigma_f), minimising |W r(p)| with
// W = diag(weight) (r unweighted, |r| the stop test), with a forward-difference
// Jacobian (step 0.2 deg, backwards at the upper bound), Marquardt's diagonal scaling and p
// clamped to [lo, hi], a parameter at a bound that the descent direction pushes outward held
// there (active set: the step in the other parameter alone): from p, at most max_iterations
// iterations, until |r| <= tolerance, no trial step (up to 8 per iteration) lowers |W r|, or both
// parameters are held. The result is the least-squares compromise
// when r = 0 is not reachable.
struct BankProfileFit {
  Eigen::Vector2d p;  // rad, (sigma_0, sigma_f)
  Eigen::Vector2d r;  // unweighted
  int iterations = 0;
};
using BankResidual = std::function<Eigen::Vector2d(const Eigen::Vector2d&)>;
BankProfileFit fit_bank_profile(const BankResidual& residual, Eigen::Vector2d p, double lo, double hi,
                                int max_iterations, double tolerance,
                                const Eigen::Vector2d& weight = Eigen::Vector2d::Ones());

}  // namespace gnc::trajectory_update
