// The on-board model the drag law evaluates: nominal atmosphere and aerodynamic tables,
// non-rotating central-gravity planet (Planet::guidance()), the capsule of Table 2.1.
// model_point() samples it at (h, v) with the derivatives the law needs; d2C_D/dM2 (not part
// of models::AeroValue) is obtained by forward-mode AD of dC_D/dM through the table's spline.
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

ModelSample model_point(const GuidanceModel& m, double altitude_m, double velocity_mps);

}  // namespace gnc::guidance
