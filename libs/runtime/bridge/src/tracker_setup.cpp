#include "gnc/bridge/tracker_setup.hpp"

#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/nodes/tracker_config_factory.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::bridge {

wire::TrackerSetup make_tracker_setup(const scenario::Scenario& s) {
  wire::TrackerSetup t;
  t.config = nodes::make_tracker_config(s);
  const guidance::GuidanceModel m = nodes::make_guidance_model(s);
  t.planet = m.planet;
  t.vehicle = m.vehicle;
  t.altitude_m = m.atmosphere.altitudes();
  t.density_kgm3 = m.atmosphere.densities();
  t.sound_speed_mps = m.atmosphere.sound_speeds();
  t.mach = m.aero.machs();
  for (double mach : t.mach) {
    const models::AeroValue<double> a = m.aero.eval(mach);
    t.cd.push_back(a.cd);
    t.cl.push_back(a.cl);
  }
  t.every_ticks = scenario::tracking_every_ticks(s);
  return t;
}

}  // namespace gnc::bridge
