#include "gnc/oracle/flight.hpp"

#include <algorithm>

#include "gnc/models/constants.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/sim/environment_simulation.hpp"

namespace gnc::oracle {

bool Flight::acceptable(const World& w) const {
  return reached && peaks.heat_flux_kw_m2 * 1e3 <= w.limits.heat_flux &&
         peaks.dynamic_pressure_kpa * 1e3 <= w.limits.dynamic_pressure && peaks.load_factor_g <= w.limits.load_factor &&
         dynamic_pressure_pa <= w.chute_limit_pa;
}

Flight fly(const World& w, const std::vector<scenario::BankPoint>& schedule) {
  sim::EnvironmentSimulation sim(w.scenario);
  scenario::OpenLoop open_loop;
  open_loop.schedule = schedule;
  const scenario::Scenario& s = w.scenario;
  constexpr double d = models::kDegToRad;
  Flight f;
  for (;;) {
    const msg::TruthState t = sim.truth();
    f.peaks.heat_flux_kw_m2 = std::max(f.peaks.heat_flux_kw_m2, t.heat_flux_wm2 / 1000.0);
    f.peaks.dynamic_pressure_kpa = std::max(f.peaks.dynamic_pressure_kpa, t.dynamic_pressure_pa / 1000.0);
    f.peaks.load_factor_g = std::max(f.peaks.load_factor_g, t.load_factor_g);
    const bool at_energy = t.energy_jkg <= w.stop_energy_jkg;
    const bool floor = t.altitude_m < s.stop.altitude_floor_m;
    const bool late = sim.time_s() >= s.stop.max_time_s;
    if (at_energy || floor || late) {
      f.reached = at_energy;
      f.message = at_energy ? "target energy reached"
                            : floor ? "altitude floor reached before the target energy"
                                    : "maximum time reached before the target energy";
      f.time_s = t.time_s;
      f.altitude_m = t.altitude_m;
      f.longitude_rad = t.longitude_rad;
      f.latitude_rad = t.latitude_rad;
      f.velocity_mps = t.velocity_mps;
      f.dynamic_pressure_pa = t.dynamic_pressure_pa;
      f.mach = t.mach;
      f.miss = guidance::miss_distance({s.entry.longitude_deg * d, s.entry.latitude_deg * d},
                                    {s.target.longitude_deg * d, s.target.latitude_deg * d}, s.target.altitude_m,
                                    {t.longitude_rad, t.latitude_rad}, t.altitude_m);
      return f;
    }
    sim.step(scenario::open_loop_bank_deg(open_loop, sim.time_s()) * d);
  }
}

}  // namespace gnc::oracle
