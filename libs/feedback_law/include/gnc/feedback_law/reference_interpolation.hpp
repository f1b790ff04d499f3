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

}  // namespace gnc::feedback_law
