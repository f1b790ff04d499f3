#include "gnc/launch/result_table.hpp"

#include <cstdio>

#include "gnc/models/constants.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::launch {

std::string result_table(const scenario::Scenario& s, const nodes::RunSummary& r, const std::string& transport) {
  constexpr double deg = 180.0 / models::kPi;
  const double q_max = scenario::max_dynamic_pressure_pa(s);
  const char* q_max_source = s.target.max_dynamic_pressure_pa ? "target.max_dynamic_pressure_pa"
                                                               : "0.5 rho_nominal(h_f) (500 m/s)^2, (6.2)";
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "scenario %s (%s): %s, %s\n"
                "  terminal   t %.1f s   h %.0f m   lon %.4f deg   lat %.4f deg   v %.1f m/s   q %.0f Pa\n"
                "  miss       horizontal %.3f km   downrange %.3f km   crossrange %.3f km   altitude %.3f km\n"
                "  peaks      heat flux %.0f kW/m2 (limit 1600)   dynamic pressure %.2f kPa (17)   load %.2f g (15)\n"
                "  parachute  q %.0f Pa at the stop, limit %.0f Pa (%s): %s\n"
                "  guidance   %u ticks   %d bank reversals   %u references\n",
                s.name.c_str(), transport.c_str(),
                r.result.status == msg::RunStatus::Completed ? "completed" : "FAILED", r.result.message.c_str(),
                r.result.time_s, r.result.altitude_m, r.result.longitude_rad * deg, r.result.latitude_rad * deg,
                r.result.velocity_mps, r.result.dynamic_pressure_pa, r.miss.horizontal_km, r.miss.downrange_km,
                r.miss.crossrange_km, r.miss.altitude_km, r.peaks.heat_flux_kw_m2, r.peaks.dynamic_pressure_kpa,
                r.peaks.load_factor_g, r.result.dynamic_pressure_pa, q_max, q_max_source,
                r.result.dynamic_pressure_pa > q_max ? "OVER the limit" : "within", r.ticks, r.reversals, r.references);
  return buf;
}

}  // namespace gnc::launch
