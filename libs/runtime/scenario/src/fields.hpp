// The one description of the scenario keys: for each section, visit(v, section) names its keys in
// file order, each with its unit and its kind of value (value_kinds.hpp: range, choices, paths);
// the member initialisers of scenario.hpp are the defaults. Parsing (parse_sections.cpp), dump
// (dump.cpp), comparison (compare.cpp) and the key table of docs/scenario.md (keys.cpp, checked
// by tests/runtime/scenario) are visitors. To add a key: a member in scenario.hpp, a line here, a row in
// docs/scenario.md. Rules between keys: validate.cpp.
//
// A visitor has
//   void operator()(const Key& key, T& value, const Kind& kind);  // one key
//   template <class S> void section(const Key& key, S& section);    // a nested section
#pragma once

#include "gnc/scenario/scenario.hpp"
#include "value_kinds.hpp"

namespace gnc::scenario::detail {

struct Key {
  const char* name;
  const char* unit = "";
  bool shown = true;  // false: dump leaves the key out (it does not apply to this scenario)
};

// Every range is physically meaningful (docs/scenario.md): a value outside cannot describe a
// Mars entry the models were built for, and would end in a misleading run.
inline const Range kLongitude = within(-360.0, 360.0);
inline const Range kLatitude = within(-90.0, 90.0);
inline const Range kBank = within(-180.0, 180.0);
inline const Range kPhase = within(-360.0, 360.0);
inline const Range kVelocity = above_up_to(0.0, 20000.0);  // m/s: beyond any Mars arrival
inline const Range kAltitude = above_up_to(0.0, 200000.0);  // m: up to the top of the atmosphere
inline const Range kAltitudeWave = within(100.0, 1.0e6);  // m: wavelength of a perturbation in altitude
inline const Range kWindSpeed = within(-500.0, 500.0);     // m/s

template <class V>
void visit(V& v, Entry& e) {
  v(Key{"altitude_m", "m"}, e.altitude_m, Number{kAltitude});
  v(Key{"longitude_deg", "deg"}, e.longitude_deg, Number{kLongitude});
  v(Key{"latitude_deg", "deg"}, e.latitude_deg, Number{kLatitude});
  v(Key{"velocity_mps", "m/s"}, e.velocity_mps, Number{kVelocity});
  v(Key{"flight_path_deg", "deg"}, e.flight_path_deg, Number{kLatitude});
  v(Key{"heading_deg", "deg"}, e.heading_deg, Number{kLongitude});
}

template <class V>
void visit(V& v, Target& t) {
  v(Key{"altitude_m", "m"}, t.altitude_m, Number{kAltitude});
  v(Key{"longitude_deg", "deg"}, t.longitude_deg, Number{kLongitude});
  v(Key{"latitude_deg", "deg"}, t.latitude_deg, Number{kLatitude});
  v(Key{"velocity_mps", "m/s"}, t.velocity_mps, Number{kVelocity});
  v(Key{"max_dynamic_pressure_pa", "Pa"}, t.max_dynamic_pressure_pa, OptionalNumber{above_up_to(0.0, 1.0e5)});
}

template <class V>
void visit(V& v, Stop& s) {
  v(Key{"energy_jkg", "J/kg"}, s.energy_jkg, OptionalNumber{above_up_to(0.0, 1.0e9)});
  v(Key{"altitude_floor_m", "m"}, s.altitude_floor_m, Number{within(0.0, 200000.0)});
  v(Key{"max_time_s", "s"}, s.max_time_s, Number{above_up_to(0.0, 100000.0)});
}

template <class V>
void visit(V& v, Planet& p) {
  v(Key{"rotation"}, p.rotation, Boolean{});
  v(Key{"j2"}, p.j2, Boolean{});
}

template <class V>
void visit(V& v, Vehicle& m) {
  v(Key{"mass_kg", "kg"}, m.mass_kg, Number{above_up_to(0.0, 100000.0)});
  v(Key{"reference_area_m2", "m2"}, m.reference_area_m2, Number{above_up_to(0.0, 1000.0)});
  v(Key{"nose_radius_m", "m"}, m.nose_radius_m, Number{above_up_to(0.0, 100.0)});
}

template <class V>
void visit(V& v, DensitySine& d) {
  v(Key{"amplitude_entry"}, d.amplitude_entry, Number{within(0.0, 0.9)});
  v(Key{"amplitude_chute"}, d.amplitude_chute, Number{within(0.0, 0.9)});
  v(Key{"wavelength_m", "m"}, d.wavelength_m, Number{kAltitudeWave});
  v(Key{"phase_deg", "deg"}, d.phase_deg, Number{kPhase});
}

template <class V>
void visit(V& v, Atmosphere& a) {
  v(Key{"table"}, a.table, Path{"builtin"});
  v(Key{"variant"}, a.variant, Choice<AtmosphereVariant>{});
  v(Key{"blend", "", a.variant == AtmosphereVariant::Nominal}, a.blend, Number{within(-1.0, 1.0)});
  v.section(Key{"density_sine"}, a.density_sine);
}

template <class V>
void visit(V& v, WindSine& w) {
  v(Key{"amplitude_entry_mps", "m/s"}, w.amplitude_entry_mps, Number{within(0.0, 500.0)});
  v(Key{"amplitude_chute_mps", "m/s"}, w.amplitude_chute_mps, Number{within(0.0, 500.0)});
  v(Key{"wavelength_m", "m"}, w.wavelength_m, Number{kAltitudeWave});
  v(Key{"phase_deg", "deg"}, w.phase_deg, Number{kPhase});
  v(Key{"direction_deg", "deg"}, w.direction_deg, Number{kPhase});
}

template <class V>
void visit(V& v, Wind& w) {
  v(Key{"model"}, w.model, Choice<WindModel>{});
  v(Key{"north_mps", "m/s", w.model == WindModel::Constant}, w.north_mps, Number{kWindSpeed});
  v(Key{"east_mps", "m/s", w.model == WindModel::Constant}, w.east_mps, Number{kWindSpeed});
  v(Key{"table", "", w.model == WindModel::Table}, w.table, Path{});
  v.section(Key{"sine", "", w.model == WindModel::Sine}, w.sine);
}

template <class V>
void visit(V& v, MachSine& m) {
  v(Key{"amplitude"}, m.amplitude, Number{within(0.0, 0.5)});
  v(Key{"wavelength_mach", "Mach"}, m.wavelength_mach, Number{within(0.1, 1000.0)});
  v(Key{"phase_deg", "deg"}, m.phase_deg, Number{kPhase});
}

template <class V>
void visit(V& v, Aerodynamics& a) {
  v(Key{"table"}, a.table, Path{"builtin"});
  v(Key{"cd_scale"}, a.cd_scale, Number{within(0.5, 1.5)});
  v(Key{"cl_scale"}, a.cl_scale, Number{within(0.5, 1.5)});
  v.section(Key{"cd_sine"}, a.cd_sine);
  v.section(Key{"cl_sine"}, a.cl_sine);
}

template <class V>
void visit(V& v, Perturbations& p) {
  // Offsets: the sums are checked too (validate.cpp).
  v(Key{"altitude_m", "m"}, p.altitude_m, Number{within(-200000.0, 200000.0)});
  v(Key{"longitude_deg", "deg"}, p.longitude_deg, Number{kLongitude});
  v(Key{"latitude_deg", "deg"}, p.latitude_deg, Number{within(-180.0, 180.0)});
  v(Key{"velocity_mps", "m/s"}, p.velocity_mps, Number{within(-20000.0, 20000.0)});
  v(Key{"flight_path_deg", "deg"}, p.flight_path_deg, Number{within(-180.0, 180.0)});
  v(Key{"heading_deg", "deg"}, p.heading_deg, Number{kLongitude});
  v(Key{"mass_kg", "kg"}, p.mass_kg, Number{within(-100000.0, 100000.0)});
}

template <class V>
void visit(V& v, Imu& i) {
  v(Key{"drag_noise_mps2", "m/s2"}, i.drag_noise_mps2, Number{within(0.0, 100.0)});
  v(Key{"lift_noise_mps2", "m/s2"}, i.lift_noise_mps2, Number{within(0.0, 100.0)});
}

template <class V>
void visit(V& v, Ekf& e) {
  v(Key{"enabled"}, e.enabled, Boolean{});
  v(Key{"process_noise", "1/s"}, e.process_noise, Number{within(0.0, 1.0)});
  v(Key{"measurement_noise_mps2", "m/s2"}, e.measurement_noise_mps2, Number{above_up_to(0.0, 100.0)});
  v(Key{"initial_variance"}, e.initial_variance, Number{within(0.0, 1.0)});
}

template <class V>
void visit(V& v, Navigation& n) {
  v(Key{"altitude_noise_m", "m"}, n.altitude_noise_m, Number{within(0.0, 100000.0)});
  v(Key{"position_noise_deg", "deg"}, n.position_noise_deg, Number{within(0.0, 90.0)});
  v(Key{"velocity_noise_mps", "m/s"}, n.velocity_noise_mps, Number{within(0.0, 10000.0)});
  v(Key{"angle_noise_deg", "deg"}, n.angle_noise_deg, Number{within(0.0, 90.0)});
  v.section(Key{"ekf"}, n.ekf);
}

template <class V>
void visit(V& v, Attitude& a) {
  v(Key{"kp", "1/s"}, a.kp, Number{within(0.0, 100.0)});
  v(Key{"ki", "1/s2"}, a.ki, Number{within(0.0, 100.0)});
  v(Key{"kd", "1/s"}, a.kd, Number{within(0.0, 100.0)});
  v(Key{"max_rate_deg_s", "deg/s"}, a.max_rate_deg_s, Number{above_up_to(0.0, 360.0)});
  v(Key{"max_accel_deg_s2", "deg/s2"}, a.max_accel_deg_s2, Number{above_up_to(0.0, 360.0)});
  v(Key{"initial_bank_deg", "deg"}, a.initial_bank_deg, Number{kBank});
  v(Key{"reversal"}, a.reversal, Choice<ReversalPath>{});
}

template <class V>
void visit(V& v, Leon2& l) {
  v(Key{"on_guest_loss"}, l.on_guest_loss, Choice<GuestLoss>{});
}

template <class V>
void visit(V& v, Asynchronous& a) {
  v(Key{"enabled"}, a.enabled, Boolean{});
  v(Key{"position_error_km", "km"}, a.position_error_km, Number{above_up_to(0.0, 10000.0)});
  v(Key{"drag_error_fraction"}, a.drag_error_fraction, Number{above_up_to(0.0, 100.0)});
}

template <class V>
void visit(V& v, SensitivityUpdate& s) {
  v(Key{"keep_reference_crossrange"}, s.keep_reference_crossrange, Boolean{});
  v(Key{"activate_bounds"}, s.activate_bounds, Boolean{});
  v(Key{"partial_steps"}, s.partial_steps, Boolean{});
  v(Key{"predictor_corrector_fallback"}, s.predictor_corrector_fallback, Boolean{});
}

template <class V>
void visit(V& v, PredictorCorrector& p) {
  v(Key{"step_s", "s"}, p.step_s, Number{above_up_to(0.0, 10.0)});
  v(Key{"max_iterations"}, p.max_iterations, Integer{1, 100});
  v(Key{"tolerance_km", "km"}, p.tolerance_km, Number{above_up_to(0.0, 10000.0)});
  v(Key{"factor_gain"}, p.factor_gain, Number{above_up_to(0.0, 1.0)});
  v(Key{"altitude_weight"}, p.altitude_weight, Number{above_up_to(0.0, 10.0)});
  v(Key{"ratio_height_m", "m"}, p.ratio_height_m, Number{above_up_to(0.0, 1e7)});
}

template <class V>
void visit(V& v, TrajectoryUpdate& t) {
  v(Key{"mode"}, t.mode, Choice<UpdateMode>{});
  v(Key{"period_s", "s"}, t.period_s, Number{above_up_to(0.0, 10000.0)});
  v(Key{"latency_s", "s"}, t.latency_s, Number{above_up_to(0.0, 10000.0)});
  v(Key{"catalog"}, t.catalog, Path{"auto", "catalog"});
  v(Key{"catalog_planet"}, t.catalog_planet, Choice<CatalogPlanet>{});
  v(Key{"fixed_reference"}, t.fixed_reference, Choice<FixedReference>{});
  v.section(Key{"asynchronous"}, t.asynchronous);
  v.section(Key{"sensitivity"}, t.sensitivity);
  v.section(Key{"predictor_corrector"}, t.predictor_corrector);
}

template <class V>
void visit(V& v, OpenLoop& o) {
  v(Key{"bank_deg", "deg"}, o, BankSchedule{within(0.0, 100000.0), kBank});
}

template <class V>
void visit(V& v, TrackingParameters& p) {
  // Rules between them (bank_min_deg < bank_max_deg, ...): guidance::check_config.
  v(Key{"omega_per_jkg", "1/(J/kg)"}, p.omega_per_jkg, OptionalNumber{above_up_to(0.0, 1.0e-3)});
  v(Key{"damping"}, p.damping, OptionalNumber{above_up_to(0.0, 10.0)});
  v(Key{"integral_pole_ratio"}, p.integral_pole_ratio, OptionalNumber{within(0.0, 10.0)});
  v(Key{"relative_error"}, p.relative_error, OptionalBoolean{});
  v(Key{"feedback_limit"}, p.feedback_limit, OptionalNumber{above_up_to(0.0, 100.0)});
  v(Key{"max_time_frequency_rad_s", "rad/s"}, p.max_time_frequency_rad_s, OptionalNumber{above_up_to(0.0, 1000.0)});
  v(Key{"bank_min_deg", "deg"}, p.bank_min_deg, OptionalNumber{within(0.0, 180.0)});
  v(Key{"bank_max_deg", "deg"}, p.bank_max_deg, OptionalNumber{within(0.0, 180.0)});
  v(Key{"engage_drag_mps2", "m/s2"}, p.engage_drag_mps2, OptionalNumber{above_up_to(0.0, 1.0e9)});
  v(Key{"blend_full_fraction"}, p.blend_full_fraction, OptionalNumber{above_up_to(0.0, 1.0)});
  v(Key{"blend_start_fraction"}, p.blend_start_fraction, OptionalNumber{Range{0.0, 1.0, false, true}});
  v(Key{"deadband_high_deg", "deg"}, p.deadband_high_deg, OptionalNumber{within(0.0, 90.0)});
  v(Key{"deadband_low_deg", "deg"}, p.deadband_low_deg, OptionalNumber{within(0.0, 90.0)});
  v(Key{"deadband_velocity_high_mps", "m/s"}, p.deadband_velocity_high_mps, OptionalNumber{within(0.0, 20000.0)});
  v(Key{"deadband_velocity_low_mps", "m/s"}, p.deadband_velocity_low_mps, OptionalNumber{within(0.0, 20000.0)});
}

template <class V>
void visit(V& v, Tracking& t) {
  v(Key{"rate_hz", "Hz"}, t.rate_hz, Number{above_up_to(0.0, 1000.0)});
  v(Key{"drag_feedback"}, t.drag_feedback, Boolean{});
  v.section(Key{"parameters"}, t.parameters);
}

template <class V>
void visit(V& v, Guidance& g) {
  v(Key{"target"}, g.target, Choice<GuidanceTarget>{});
  v(Key{"external"}, g.external, RoleList{});
  v.section(Key{"leon2"}, g.leon2);
  v.section(Key{"trajectory_update"}, g.trajectory_update);
  v.section(Key{"open_loop"}, g.open_loop);
  v.section(Key{"tracking"}, g.tracking);
}

template <class V>
void visit(V& v, Simulation& m) {
  v(Key{"rate_hz", "Hz"}, m.rate_hz, Number{above_up_to(0.0, 1000.0)});
  v(Key{"rtol"}, m.rtol, Number{within(1e-15, 1e-2)});
  v(Key{"atol"}, m.atol, Number{within(1e-15, 1.0)});
  v(Key{"realtime_factor"}, m.realtime_factor, Number{within(0.0, 1000.0)});
}

template <class V>
void visit(V& v, Transport& t) {
  v(Key{"domain_id"}, t.domain_id, DomainId{});
  v(Key{"interfaces"}, t.interfaces, Ipv4List{});
  v(Key{"peers"}, t.peers, Ipv4List{});
  v(Key{"timeout_s", "s"}, t.timeout_s, Number{above_up_to(0.0, 86400.0)});
  v(Key{"security"}, t.security, SecurityChoice{});
}

template <class V>
void visit(V& v, Output& o) {
  v(Key{"dir"}, o.dir, OutputDir{});
  v(Key{"record"}, o.record, Text{});
}

template <class V>
void visit(V& v, Scenario& s) {
  v(Key{"name"}, s.name, Name{});
  v(Key{"seed"}, s.seed, Integer{});
  v.section(Key{"entry"}, s.entry);
  v.section(Key{"target"}, s.target);
  v.section(Key{"stop"}, s.stop);
  v.section(Key{"planet"}, s.planet);
  v.section(Key{"vehicle"}, s.vehicle);
  v.section(Key{"atmosphere"}, s.atmosphere);
  v.section(Key{"wind"}, s.wind);
  v.section(Key{"aerodynamics"}, s.aerodynamics);
  v.section(Key{"perturbations"}, s.perturbations);
  v.section(Key{"imu"}, s.imu);
  v.section(Key{"navigation"}, s.navigation);
  v.section(Key{"attitude"}, s.attitude);
  v.section(Key{"guidance"}, s.guidance);
  v.section(Key{"simulation"}, s.simulation);
  v.section(Key{"transport"}, s.transport);
  v.section(Key{"output"}, s.output);
}

// The key names of a section, in visit order (the allowed keys when reading it).
struct KeyNames {
  std::vector<std::string> names;
  template <class T, class K>
  void operator()(const Key& k, T&, const K&) { names.push_back(k.name); }
  template <class S>
  void section(const Key& k, S&) { names.push_back(k.name); }
};

template <class S>
std::vector<std::string> key_names() {
  S s;
  KeyNames n;
  visit(n, s);
  return n.names;
}

}  // namespace gnc::scenario::detail
