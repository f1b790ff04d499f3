#include "gnc/guidance/guidance_model.hpp"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/autodiff.hpp"

namespace gnc::guidance {

ModelSample model_point(const GuidanceModel& m, double h, double v) {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const models::AtmosphereValue<double> atm = m.atmosphere.eval(h);
  ModelSample s;
  s.mach = v / atm.c;  // (2.6)
  const Ad mach(s.mach, 1, 0);
  const models::AeroValue<Ad> co = m.aero.eval(mach);
  DragModelPoint& p = s.point;
  p.rho = atm.rho;
  p.rho_h = atm.drho_dh;
  p.rho_hh = atm.d2rho_dh2;
  p.c = atm.c;
  p.c_h = atm.dc_dh;
  p.c_hh = atm.d2c_dh2;
  p.cd = co.cd.value();
  p.cd_m = co.dcd_dm.value();
  p.cd_mm = co.dcd_dm.derivatives()[0];
  s.cl = co.cl.value();
  s.drag = models::aero_accelerations(atm.rho, v, p.cd, s.cl, m.vehicle.mass, m.vehicle.area).drag;  // (2.2)
  return s;
}

}  // namespace gnc::guidance
