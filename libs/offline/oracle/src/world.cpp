#include "gnc/oracle/world.hpp"

#include "gnc/models/constants.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::oracle {

World make_world(const scenario::Scenario& s) {
  World w;
  w.scenario = s;
  w.model = sim::make_truth_model(s);
  w.wind = sim::make_wind(s);
  w.attitude = sim::make_attitude_config(s.attitude);
  w.entry = sim::entry_state(s);
  w.initial_bank_rad = s.attitude.initial_bank_deg * models::kDegToRad;
  w.step_s = scenario::step_s(s);
  w.stop_energy_jkg = scenario::stop_energy_jkg(s);
  w.target_longitude_rad = s.target.longitude_deg * models::kDegToRad;
  w.target_latitude_rad = s.target.latitude_deg * models::kDegToRad;
  w.target_altitude_m = s.target.altitude_m;
  w.target_velocity_mps = s.target.velocity_mps;
  w.chute_limit_pa = scenario::max_dynamic_pressure_pa(s);
  w.altitude_floor_m = s.stop.altitude_floor_m;
  w.max_time_s = s.stop.max_time_s;
  return w;
}

}  // namespace gnc::oracle
