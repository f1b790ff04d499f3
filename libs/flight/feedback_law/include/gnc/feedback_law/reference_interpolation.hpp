// Sensitivity interpolation between neighbouring references (thesis Section 5.6.3, (5.76)):
// every reference shares one layout in its own normalised time (Remark 5.78), so the surface
// interpolation Xi of (5.77) along the nominal reduces to interpolating, entry by entry at the
// same problem-specific grid index, between the references below and above tau(r) with the
// weight s = (tau(r) - tau(j)) / (tau(j+1) - tau(j)) (linear in the initial condition, exact at
// the data points). Admissible only on one continuously differentiable arc: when the two
// references have different active sets the nearer one is used unchanged.
#pragma once

#include "gnc/feedback_law/catalog.hpp"

namespace gnc::feedback_law {

bool same_active_set(const sensitivity::SensitivityData& a, const sensitivity::SensitivityData& b);

// out = (1 - s) a + s b for z0, p0, dz/dp, dz/dq and the multiplier data; active set, bounds
// and sizes from a (a and b must have the same active set). z_offset is left as it is
// (Algorithm 1 steps from z0, p0). Reuses out's storage when the sizes are unchanged.
void interpolate_reference(const sensitivity::SensitivityData& a, const sensitivity::SensitivityData& b, double s,
                           sensitivity::SensitivityData& out);

// z of the sub-problem started on the nominal at tau0, taken from the catalog's nominal
// solution by the Principle of Optimality (5.68), (5.69) (Algorithm 3, line 9): controls and
// node states linearly interpolated on nominal_tau at tau0 + (1 - tau0) tau_i, the
// time-to-go t_d* (1 - tau0) (5.70). Requires catalog.with_nominal().
void nominal_solution_at(const Catalog& catalog, double tau0, Eigen::VectorXd& z);

// The reference solution at tau(r) = (1 - s) tau(j) + s tau(j+1) (requires with_nominal()):
// the nominal solution at tau(r) plus the interpolated difference between each reference's
// own solution and the nominal solution at its tau, i.e.
//   z = N(tau(r)) + (1 - s) (z_j - N(tau(j))) + s (z_{j+1} - N(tau(j+1))),
// exact at the references and free of the O(h^2) error of interpolating the solutions
// themselves across the reference spacing. `scratch` is reused storage.
void reference_solution(const Catalog& catalog, int j, double s, double tau_r, Eigen::VectorXd& z,
                        Eigen::VectorXd& scratch);

}  // namespace gnc::feedback_law
