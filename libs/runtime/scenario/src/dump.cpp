#include "gnc/scenario/dump.hpp"

#include <cstdio>
#include <sstream>

#include "gnc/scenario/derived.hpp"
#include "scalar_text.hpp"

namespace gnc::scenario {
namespace {

using detail::format_number;

// A double-quoted YAML string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string boolean(bool b) { return b ? "true" : "false"; }

std::string string_list(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
  return out + "]";
}

class Writer {
 public:
  void open(const std::string& key) { line(key + ":"), ++depth_; }
  void close() { --depth_; }
  void kv(const std::string& key, const std::string& value) { line(key + ": " + value); }
  void kv(const std::string& key, double value) { kv(key, format_number(value)); }
  void line(const std::string& text) { out_ << std::string(2 * depth_, ' ') << text << "\n"; }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  int depth_ = 0;
};

void mach_sine(Writer& w, const std::string& key, const MachSine& m) {
  w.open(key);
  w.kv("amplitude", m.amplitude);
  w.kv("wavelength_mach", m.wavelength_mach);
  w.kv("phase_deg", m.phase_deg);
  w.close();
}

void guidance(Writer& w, const Guidance& g) {
  w.open("guidance");
  w.kv("target", to_string(g.target));
  w.open("leon2");
  w.kv("on_guest_loss", to_string(g.leon2.on_guest_loss));
  w.close();
  w.open("trajectory_update");
  w.kv("mode", to_string(g.trajectory_update.mode));
  w.kv("period_s", g.trajectory_update.period_s);
  w.kv("latency_s", g.trajectory_update.latency_s);
  w.kv("catalog", quoted(g.trajectory_update.catalog));
  w.kv("fixed_reference", to_string(g.trajectory_update.fixed_reference));
  w.open("asynchronous");
  w.kv("enabled", boolean(g.trajectory_update.asynchronous.enabled));
  w.kv("position_error_km", g.trajectory_update.asynchronous.position_error_km);
  w.kv("drag_error_fraction", g.trajectory_update.asynchronous.drag_error_fraction);
  w.close();
  w.open("sensitivity");
  w.kv("keep_reference_crossrange", boolean(g.trajectory_update.sensitivity.keep_reference_crossrange));
  w.kv("activate_bounds", boolean(g.trajectory_update.sensitivity.activate_bounds));
  w.kv("partial_steps", boolean(g.trajectory_update.sensitivity.partial_steps));
  w.kv("predictor_corrector_fallback", boolean(g.trajectory_update.sensitivity.predictor_corrector_fallback));
  w.close();
  w.open("predictor_corrector");
  w.kv("step_s", g.trajectory_update.predictor_corrector.step_s);
  w.kv("max_iterations", std::to_string(g.trajectory_update.predictor_corrector.max_iterations));
  w.kv("tolerance_km", g.trajectory_update.predictor_corrector.tolerance_km);
  w.kv("factor_gain", g.trajectory_update.predictor_corrector.factor_gain);
  w.close();
  w.close();
  w.open("open_loop");
  if (g.open_loop.schedule.empty()) {
    w.kv("bank_deg", g.open_loop.constant_bank_deg);
  } else {
    std::string list = "[";
    for (size_t i = 0; i < g.open_loop.schedule.size(); ++i)
      list += (i ? ", [" : "[") + format_number(g.open_loop.schedule[i].time_s) + ", " +
              format_number(g.open_loop.schedule[i].bank_deg) + "]";
    w.kv("bank_deg", list + "]");
  }
  w.close();
  w.open("tracking");
  w.kv("rate_hz", g.tracking.rate_hz);
  w.kv("drag_feedback", boolean(g.tracking.drag_feedback));
  if (g.tracking.parameters.empty()) {
    w.kv("parameters", "{}");
  } else {
    w.open("parameters");
    for (const auto& [k, v] : g.tracking.parameters) w.kv(quoted(k), v);
    w.close();
  }
  w.close();
  w.close();
}

}  // namespace

std::string dump_scenario(const Scenario& s) {
  Writer w;
  w.line("# Fully resolved scenario (every default written out); docs/scenario.md explains the keys.");
  w.kv("name", quoted(s.name));
  w.kv("seed", std::to_string(s.seed));
  w.open("entry");
  w.kv("altitude_m", s.entry.altitude_m);
  w.kv("longitude_deg", s.entry.longitude_deg);
  w.kv("latitude_deg", s.entry.latitude_deg);
  w.kv("velocity_mps", s.entry.velocity_mps);
  w.kv("flight_path_deg", s.entry.flight_path_deg);
  w.kv("heading_deg", s.entry.heading_deg);
  w.close();
  w.open("target");
  w.kv("altitude_m", s.target.altitude_m);
  w.kv("longitude_deg", s.target.longitude_deg);
  w.kv("latitude_deg", s.target.latitude_deg);
  w.kv("velocity_mps", s.target.velocity_mps);
  w.close();
  w.open("stop");
  if (s.stop.energy_jkg)
    w.kv("energy_jkg", *s.stop.energy_jkg);
  else
    w.line("# energy_jkg not given: E(target) = " + format_number(stop_energy_jkg(s)) + " J/kg by (2.20)");
  w.kv("altitude_floor_m", s.stop.altitude_floor_m);
  w.kv("max_time_s", s.stop.max_time_s);
  w.close();
  w.open("planet");
  w.kv("rotation", boolean(s.planet.rotation));
  w.kv("j2", boolean(s.planet.j2));
  w.close();
  w.open("vehicle");
  w.kv("mass_kg", s.vehicle.mass_kg);
  w.kv("reference_area_m2", s.vehicle.reference_area_m2);
  w.kv("nose_radius_m", s.vehicle.nose_radius_m);
  w.close();
  w.open("atmosphere");
  w.kv("table", quoted(s.atmosphere.table));
  w.kv("variant", to_string(s.atmosphere.variant));
  if (s.atmosphere.variant == AtmosphereVariant::Nominal) w.kv("blend", s.atmosphere.blend);
  w.open("density_sine");
  w.kv("amplitude_entry", s.atmosphere.density_sine.amplitude_entry);
  w.kv("amplitude_chute", s.atmosphere.density_sine.amplitude_chute);
  w.kv("wavelength_m", s.atmosphere.density_sine.wavelength_m);
  w.kv("phase_deg", s.atmosphere.density_sine.phase_deg);
  w.close();
  w.close();
  w.open("wind");
  w.kv("model", to_string(s.wind.model));
  if (s.wind.model == WindModel::Constant) {
    w.kv("north_mps", s.wind.north_mps);
    w.kv("east_mps", s.wind.east_mps);
  }
  if (s.wind.model == WindModel::Table) w.kv("table", quoted(s.wind.table));
  if (s.wind.model == WindModel::Sine) {
    w.open("sine");
    w.kv("amplitude_entry_mps", s.wind.sine.amplitude_entry_mps);
    w.kv("amplitude_chute_mps", s.wind.sine.amplitude_chute_mps);
    w.kv("wavelength_m", s.wind.sine.wavelength_m);
    w.kv("phase_deg", s.wind.sine.phase_deg);
    w.kv("direction_deg", s.wind.sine.direction_deg);
    w.close();
  }
  w.close();
  w.open("aerodynamics");
  w.kv("table", quoted(s.aerodynamics.table));
  w.kv("cd_scale", s.aerodynamics.cd_scale);
  w.kv("cl_scale", s.aerodynamics.cl_scale);
  mach_sine(w, "cd_sine", s.aerodynamics.cd_sine);
  mach_sine(w, "cl_sine", s.aerodynamics.cl_sine);
  w.close();
  w.open("perturbations");
  w.kv("altitude_m", s.perturbations.altitude_m);
  w.kv("longitude_deg", s.perturbations.longitude_deg);
  w.kv("latitude_deg", s.perturbations.latitude_deg);
  w.kv("velocity_mps", s.perturbations.velocity_mps);
  w.kv("flight_path_deg", s.perturbations.flight_path_deg);
  w.kv("heading_deg", s.perturbations.heading_deg);
  w.kv("mass_kg", s.perturbations.mass_kg);
  w.close();
  w.open("imu");
  w.kv("drag_noise_mps2", s.imu.drag_noise_mps2);
  w.kv("lift_noise_mps2", s.imu.lift_noise_mps2);
  w.close();
  w.open("navigation");
  w.kv("altitude_noise_m", s.navigation.altitude_noise_m);
  w.kv("position_noise_deg", s.navigation.position_noise_deg);
  w.kv("velocity_noise_mps", s.navigation.velocity_noise_mps);
  w.kv("angle_noise_deg", s.navigation.angle_noise_deg);
  w.open("ekf");
  w.kv("enabled", boolean(s.navigation.ekf.enabled));
  w.kv("process_noise", s.navigation.ekf.process_noise);
  w.kv("measurement_noise_mps2", s.navigation.ekf.measurement_noise_mps2);
  w.kv("initial_variance", s.navigation.ekf.initial_variance);
  w.close();
  w.close();
  w.open("attitude");
  w.kv("kp", s.attitude.kp);
  w.kv("ki", s.attitude.ki);
  w.kv("kd", s.attitude.kd);
  w.kv("max_rate_deg_s", s.attitude.max_rate_deg_s);
  w.kv("max_accel_deg_s2", s.attitude.max_accel_deg_s2);
  w.kv("initial_bank_deg", s.attitude.initial_bank_deg);
  w.kv("reversal", to_string(s.attitude.reversal));
  w.close();
  guidance(w, s.guidance);
  w.open("simulation");
  w.kv("rate_hz", s.simulation.rate_hz);
  w.kv("rtol", s.simulation.rtol);
  w.kv("atol", s.simulation.atol);
  w.kv("realtime_factor", s.simulation.realtime_factor);
  w.close();
  w.open("transport");
  w.kv("domain_id", s.transport.domain_id ? std::to_string(*s.transport.domain_id) : "auto");
  w.kv("interfaces", string_list(s.transport.interfaces));
  w.kv("peers", string_list(s.transport.peers));
  w.kv("timeout_s", s.transport.timeout_s);
  w.close();
  w.open("output");
  w.kv("dir", quoted(s.output.dir));
  w.kv("record", quoted(s.output.record));
  w.close();
  return w.text();
}

}  // namespace gnc::scenario
