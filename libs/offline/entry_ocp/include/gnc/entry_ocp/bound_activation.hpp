// The activation data of an inactive variable bound (sensitivity::BoundActivation, docs/
// feedback_law.md "Bound activation"): the column that the bound would have in dz/dq (5.16)
// if the active set were augmented by it. Computed by ocp::analyse at the same KKT point with
// the bound's multiplier marked active, so the augmented KKT matrix (5.8) is factorised once
// more; the entry of the variable itself is set to exactly +1 (upper) or -1 (lower), which
// g_a dz/dq = I makes it up to rounding.
#pragma once

#include "gnc/ocp/sensitivity_analysis.hpp"
#include "gnc/sensitivity/sensitivity_data.hpp"

namespace gnc::entry_ocp {

// Throws ocp::SensitivityError when the augmented KKT matrix is singular or the bound is
// infinite or active at the point already.
sensitivity::BoundActivation bound_activation(const ocp::KktPoint& point, int variable, bool upper);

}  // namespace gnc::entry_ocp
