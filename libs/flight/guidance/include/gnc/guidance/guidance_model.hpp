// The on-board model the drag law evaluates: nominal atmosphere and aerodynamic tables,
// non-rotating central-gravity planet (Planet::guidance()), the capsule of Table 2.1.
// model_point() samples it at (h, v) with the derivatives the law needs; d2C_D/dM2 (not part
// of models::AeroValue) is obtained by forward-mode AD of dC_D/dM through the table's spline.
//
// Altitude smoothing (window w > 0): the altitude derivatives of ln(rho) and c are replaced by
// central differences over h +- w,
//   (ln rho)'  = (l(h+w) - l(h-w)) / (2w),   (ln rho)'' = (l(h+w) - 2 l(h) + l(h-w)) / w^2,
// (same for c). The interpolating spline of the tabulated atmosphere rings in its second
// derivative near the kinks of the temperature profile (|(ln rho)''| up to 6e-8 1/m^2 against
// ~1e-9 between them), and in steep flight the linearising command amplifies (ln rho)'' by
// sin^2(gamma)/(D |b|) (about 10 per 1e-8 at D = 10 m/s^2): the law would chatter between the
// bank limits. w = 0 gives the exact model (used to test a and b).
#pragma once

#include "gnc/guidance/drag_law.hpp"
#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere.hpp"
#include "gnc/models/entry_model.hpp"

namespace gnc::guidance {

using GuidanceModel = models::EntryModel<models::AtmosphereTable, models::AeroTable>;

struct ModelSample {
  DragModelPoint point;
  double mach = 0.0;
  double cl = 0.0;
  double drag = 0.0;  // unscaled model drag rho v^2 C_D S/(2m) (3.21) [m/s^2]
};

ModelSample model_point(const GuidanceModel& m, double altitude_m, double velocity_mps,
                        double altitude_window_m = 0.0);

}  // namespace gnc::guidance
