#include "gnc/guidance/guidance_model.hpp"

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/autodiff.hpp"

namespace gnc::guidance {

ModelSample model_point(const GuidanceModel& m, double h, double v, double w) {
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
  if (w > 0.0) {
    const models::AtmosphereValue<double> up = m.atmosphere.eval(h + w);
    const models::AtmosphereValue<double> dn = m.atmosphere.eval(h - w);
    const double lp = std::log(up.rho), l0 = std::log(atm.rho), lm = std::log(dn.rho);
    const double l_h = (lp - lm) / (2.0 * w);
    const double l_hh = (lp - 2.0 * l0 + lm) / (w * w);
    p.rho_h = atm.rho * l_h;                  // rho' = rho (ln rho)'
    p.rho_hh = atm.rho * (l_hh + l_h * l_h);  // rho'' = rho ((ln rho)'' + (ln rho)'^2)
    p.c_h = (up.c - dn.c) / (2.0 * w);
    p.c_hh = (up.c - 2.0 * atm.c + dn.c) / (w * w);
  }
  s.drag = models::aero_accelerations(atm.rho, v, p.cd, s.cl, m.vehicle.mass, m.vehicle.area).drag;  // (2.2)
  return s;
}

}  // namespace gnc::guidance
