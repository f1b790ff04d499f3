// Field-by-field equality of scenarios.
#include <tuple>

#include "gnc/scenario/scenario.hpp"

namespace gnc::scenario {
namespace {

auto tie(const Entry& e) {
  return std::tie(e.altitude_m, e.longitude_deg, e.latitude_deg, e.velocity_mps, e.flight_path_deg, e.heading_deg);
}
auto tie(const Target& t) { return std::tie(t.altitude_m, t.longitude_deg, t.latitude_deg, t.velocity_mps); }
auto tie(const Stop& s) { return std::tie(s.energy_jkg, s.altitude_floor_m, s.max_time_s); }
auto tie(const Planet& p) { return std::tie(p.rotation, p.j2); }
auto tie(const Vehicle& v) { return std::tie(v.mass_kg, v.reference_area_m2, v.nose_radius_m); }
auto tie(const DensitySine& d) { return std::tie(d.amplitude_entry, d.amplitude_chute, d.wavelength_m, d.phase_deg); }
auto tie(const Atmosphere& a) { return std::tuple_cat(std::tie(a.table, a.variant, a.blend), tie(a.density_sine)); }
auto tie(const WindSine& w) {
  return std::tie(w.amplitude_entry_mps, w.amplitude_chute_mps, w.wavelength_m, w.phase_deg, w.direction_deg);
}
auto tie(const Wind& w) { return std::tuple_cat(std::tie(w.model, w.north_mps, w.east_mps, w.table), tie(w.sine)); }
auto tie(const MachSine& m) { return std::tie(m.amplitude, m.wavelength_mach, m.phase_deg); }
auto tie(const Aerodynamics& a) {
  return std::tuple_cat(std::tie(a.table, a.cd_scale, a.cl_scale), tie(a.cd_sine), tie(a.cl_sine));
}
auto tie(const Perturbations& p) {
  return std::tie(p.altitude_m, p.longitude_deg, p.latitude_deg, p.velocity_mps, p.flight_path_deg, p.heading_deg,
                  p.mass_kg);
}
auto tie(const Imu& i) { return std::tie(i.drag_noise_mps2, i.lift_noise_mps2); }
auto tie(const Ekf& e) { return std::tie(e.enabled, e.process_noise, e.measurement_noise_mps2, e.initial_variance); }
auto tie(const Navigation& n) {
  return std::tuple_cat(
      std::tie(n.altitude_noise_m, n.position_noise_deg, n.velocity_noise_mps, n.angle_noise_deg), tie(n.ekf));
}
auto tie(const Attitude& a) {
  return std::tie(a.kp, a.ki, a.kd, a.max_rate_deg_s, a.max_accel_deg_s2, a.initial_bank_deg, a.reversal);
}
auto tie(const Asynchronous& a) { return std::tie(a.enabled, a.position_error_km, a.drag_error_fraction); }
auto tie(const SensitivityUpdate& s) {
  return std::tie(s.keep_reference_crossrange, s.activate_bounds, s.partial_steps, s.predictor_corrector_fallback);
}
auto tie(const PredictorCorrector& p) {
  return std::tie(p.step_s, p.max_iterations, p.tolerance_km, p.factor_gain);
}
auto tie(const TrajectoryUpdate& t) {
  return std::tuple_cat(std::tie(t.mode, t.period_s, t.latency_s, t.catalog, t.fixed_reference), tie(t.asynchronous),
                        tie(t.sensitivity), tie(t.predictor_corrector));
}
bool same(const OpenLoop& a, const OpenLoop& b) {
  if (a.constant_bank_deg != b.constant_bank_deg || a.schedule.size() != b.schedule.size()) return false;
  for (size_t i = 0; i < a.schedule.size(); ++i)
    if (a.schedule[i].time_s != b.schedule[i].time_s || a.schedule[i].bank_deg != b.schedule[i].bank_deg)
      return false;
  return true;
}
auto tie(const Tracking& t) { return std::tie(t.rate_hz, t.drag_feedback, t.parameters); }
bool same(const Guidance& a, const Guidance& b) {
  return a.target == b.target && a.leon2.on_guest_loss == b.leon2.on_guest_loss && tie(a.trajectory_update) == tie(b.trajectory_update) &&
         same(a.open_loop, b.open_loop) && tie(a.tracking) == tie(b.tracking);
}
auto tie(const Simulation& s) { return std::tie(s.rate_hz, s.rtol, s.atol, s.realtime_factor); }
auto tie(const Transport& t) { return std::tie(t.domain_id, t.interfaces, t.peers, t.timeout_s); }
auto tie(const Output& o) { return std::tie(o.dir, o.record); }

}  // namespace

bool operator==(const Scenario& a, const Scenario& b) {
  return a.name == b.name && a.seed == b.seed && tie(a.entry) == tie(b.entry) && tie(a.target) == tie(b.target) &&
         tie(a.stop) == tie(b.stop) && tie(a.planet) == tie(b.planet) && tie(a.vehicle) == tie(b.vehicle) &&
         tie(a.atmosphere) == tie(b.atmosphere) && tie(a.wind) == tie(b.wind) &&
         tie(a.aerodynamics) == tie(b.aerodynamics) && tie(a.perturbations) == tie(b.perturbations) &&
         tie(a.imu) == tie(b.imu) && tie(a.navigation) == tie(b.navigation) && tie(a.attitude) == tie(b.attitude) &&
         same(a.guidance, b.guidance) && tie(a.simulation) == tie(b.simulation) &&
         tie(a.transport) == tie(b.transport) && tie(a.output) == tie(b.output);
}

}  // namespace gnc::scenario
