// Everything Algorithm 1 needs about one nominal solution, as plain Eigen data (prepared
// offline by gnc_ocp, later serialised into a catalog).
//
// Active set (order of the columns of dzdq and of the rows of mu): first the active
// constraints of g (all equalities and the active inequalities, ascending index m), then the
// active variable bounds (ascending variable index). An active bound on variable i is the
// constraint s (z_i - b) <= 0 with s = +1 for an upper and s = -1 for a lower bound.
//
// Sign convention of dz/dq: the perturbed constraints are g_a(z, p) - q = 0 (5.15), so
// g_a dz/dq = I and the corrector that removes a constraint error eps is z - dz/dq eps. The
// thesis writes (5.17) with a plus sign, which matches the convention g_a + q = 0; the result
// is the same iteration.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gnc::sensitivity {

struct ActiveBound {
  int variable = 0;
  bool upper = false;
  double bound = 0.0;
};

// An inactive variable bound that the corrector may make active (docs/feedback_law.md "Bound
// activation"): direction is the column dz/dq that the bound s (z_i - b) <= 0 would have in
// dz/dq if it were active (5.16 with the active set augmented by it; direction[i] = s). With
// B = dz/dq of the active set, the augmented sensitivities are then, by the Schur complement
// of the augmented KKT matrix (5.8), dz/dq_aug = [B - direction B(i,:) s, direction] and
// dz/dp_aug = dz/dp - direction dz/dp(i,:) s: one nz vector per bound instead of a second set.
// Remark 5.30's control clamp is the special case direction = s e_i.
struct BoundActivation {
  ActiveBound bound;
  Eigen::VectorXd direction;  // nz
};

struct SensitivityData {
  Eigen::VectorXd z0;        // nominal solution z*(p0)
  Eigen::VectorXd p0;        // nominal parameter
  Eigen::VectorXd z_offset;  // z0 - dz/dp p0, prepared offline (5.13b)
  Eigen::MatrixXd dzdp;      // nz x np (5.10)
  Eigen::MatrixXd dzdq;      // nz x na (5.16), columns in active-set order
  Eigen::VectorXd mu0;       // active multipliers (>= 0 for active inequalities)
  Eigen::MatrixXd dmudp;     // na x np (5.10)
  Eigen::MatrixXd dmudq;     // na x na
  std::vector<int> active_constraints;  // indices m of g in the active set
  std::vector<ActiveBound> active_bounds;
  int n_eq = 0;              // g(0..n_eq-1) are equalities, the rest inequalities <= 0
  Eigen::VectorXd z_lower;   // variable bounds (+-infinity where unbounded)
  Eigen::VectorXd z_upper;
  int n_controls = 0;        // z(0..n_controls-1) are controls (pure control bounds, Remark 5.30)
  int nx = 0;                // states, for the per-state defect norms (5.29)
  int defects_per_state = 0; // defect of state j at arc k is g(j * defects_per_state + k) (E.4)
  std::vector<BoundActivation> activations;  // optional, bounds inactive here (not in active_bounds)

  int na() const { return static_cast<int>(active_constraints.size() + active_bounds.size()); }
};

}  // namespace gnc::sensitivity
