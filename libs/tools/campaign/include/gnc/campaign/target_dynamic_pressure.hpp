// The parachute-opening dynamic pressure of the target state itself under a case's atmosphere and
// wind: what a guidance that ended exactly on target (target.altitude_m, target.velocity_mps of
// ground speed along the approach course) would see, 0.5 rho(h) |v - w(h)|^2 (2.3). Counted over
// the cases (summary chute_q_target_over_limit) it separates the share of chute_q_over_limit that
// no guidance flying to the target can avoid from the guidance's own (docs/montecarlo.md).
#pragma once

#include "gnc/scenario/scenario.hpp"

namespace gnc::campaign {

double target_dynamic_pressure_pa(const scenario::Scenario& s);

}  // namespace gnc::campaign
