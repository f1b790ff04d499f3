#include "parse_sections.hpp"

#include <cctype>
#include <filesystem>

#include "enum_names.hpp"
#include "scalar_text.hpp"

namespace gnc::scenario::detail {
namespace {

const Range kLongitude = within(-360.0, 360.0);
const Range kLatitude = within(-90.0, 90.0);
const Range kBank = within(-180.0, 180.0);

bool valid_name(const std::string& n) {
  if (n.empty() || n[0] == '.') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

// "builtin", or a CSV path made absolute against the scenario's folder.
void table_path(Section& s, const std::string& key, std::string& out) {
  std::string text;
  s.string(key, text);
  if (!s.value(key)) return;
  if (text.empty()) s.fail(key, "must be builtin or a CSV file path, got an empty text");
  if (text == "builtin") {
    out = text;
    return;
  }
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(s.context().base_dir()) / p;
  out = p.lexically_normal().string();
}

// "auto", or a catalog path made absolute against the scenario's folder.
void catalog_path(Section& s, std::string& out) {
  std::string text;
  s.string("catalog", text);
  if (!s.value("catalog")) return;
  if (text.empty()) s.fail("catalog", "must be auto or a catalog file path, got an empty text");
  if (text == "auto") {
    out = text;
    return;
  }
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(s.context().base_dir()) / p;
  out = p.lexically_normal().string();
}

bool valid_ipv4(const std::string& t) {
  int parts = 0;
  size_t i = 0;
  while (true) {
    size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    if (i == start || i - start > 3 || std::stoi(t.substr(start, i - start)) > 255) return false;
    ++parts;
    if (i == t.size()) return parts == 4;
    if (t[i] != '.' || parts == 4) return false;
    ++i;
  }
}

void ipv4_list(Section& s, const std::string& key, std::vector<std::string>& out) {
  const YAML::Node* v = s.value(key);
  if (!v) return;
  if (v->IsNull()) {
    out.clear();
    return;
  }
  if (!v->IsSequence()) s.fail(key, "expected a list of IPv4 addresses, got " + describe(*v));
  out.clear();
  for (size_t i = 0; i < v->size(); ++i) {
    YAML::Node e = (*v)[i];
    std::string path = s.path_of(key) + "[" + std::to_string(i) + "]";
    if (!e.IsScalar() || !valid_ipv4(e.Scalar()))
      s.context().fail(place_of(e.Mark()), path, "expected an IPv4 address like 127.0.0.1, got " + describe(e));
    out.push_back(e.Scalar());
  }
}

void read_entry(Section s, Entry& e) {
  s.number("altitude_m", e.altitude_m, above_up_to(0.0, 200000.0));
  s.number("longitude_deg", e.longitude_deg, kLongitude);
  s.number("latitude_deg", e.latitude_deg, kLatitude);
  s.number("velocity_mps", e.velocity_mps, above_up_to(0.0, 20000.0));
  s.number("flight_path_deg", e.flight_path_deg, kLatitude);
  s.number("heading_deg", e.heading_deg, kLongitude);
}

void read_target(Section s, Target& t) {
  s.number("altitude_m", t.altitude_m, above_up_to(0.0, 200000.0));
  s.number("longitude_deg", t.longitude_deg, kLongitude);
  s.number("latitude_deg", t.latitude_deg, kLatitude);
  s.number("velocity_mps", t.velocity_mps, greater_than(0.0));
}

void read_stop(Section s, Stop& t) {
  s.optional_number("energy_jkg", t.energy_jkg, any_value());
  s.number("altitude_floor_m", t.altitude_floor_m, at_least(0.0));
  s.number("max_time_s", t.max_time_s, greater_than(0.0));
}

void read_atmosphere(Section s, Atmosphere& a) {
  table_path(s, "table", a.table);
  s.choice("variant", a.variant, variant_names());
  s.number("blend", a.blend, within(-1.0, 1.0));
  if (a.table != "builtin") {
    if (a.variant != AtmosphereVariant::Nominal) s.fail("variant", "applies to table: builtin only");
    if (a.blend != 0.0) s.fail("blend", "applies to table: builtin only");
  }
  if (a.variant != AtmosphereVariant::Nominal) {
    if (s.value("blend"))
      s.fail("blend", std::string("cannot be combined with atmosphere.variant: ") + to_string(a.variant) +
                          "; give one of them");
    a.blend = a.variant == AtmosphereVariant::ColdClear ? -1.0 : 1.0;
  }
  Section d = s.section("density_sine", {"amplitude_entry", "amplitude_chute", "wavelength_m", "phase_deg"});
  d.number("amplitude_entry", a.density_sine.amplitude_entry, within(0.0, 0.9));
  d.number("amplitude_chute", a.density_sine.amplitude_chute, within(0.0, 0.9));
  d.number("wavelength_m", a.density_sine.wavelength_m, greater_than(0.0));
  d.number("phase_deg", a.density_sine.phase_deg, any_value());
}

void read_wind(Section s, Wind& w) {
  s.choice("model", w.model, wind_model_names());
  s.number("north_mps", w.north_mps, any_value());
  s.number("east_mps", w.east_mps, any_value());
  table_path(s, "table", w.table);
  if (w.model != WindModel::Constant) {  // non-zero components would be silently ignored
    const std::string why = std::string("is used with wind.model: constant only (model is ") + to_string(w.model) + ")";
    if (w.north_mps != 0.0) s.fail("north_mps", why);
    if (w.east_mps != 0.0) s.fail("east_mps", why);
  }
  if (w.model == WindModel::Table && w.table.empty())
    s.fail("model", "table needs wind.table: a CSV file (altitude_m, north_mps, east_mps)");
  if (w.model != WindModel::Table && !w.table.empty())
    s.fail("table", std::string("is used with wind.model: table only (model is ") + to_string(w.model) + ")");
  if (w.table == "builtin") s.fail("table", "must be a CSV file path (there is no builtin wind table)");
  if (w.model != WindModel::Sine && s.value("sine"))
    s.fail("sine", std::string("is used with wind.model: sine only (model is ") + to_string(w.model) + ")");
  Section n = s.section("sine", {"amplitude_entry_mps", "amplitude_chute_mps", "wavelength_m", "phase_deg",
                                 "direction_deg"});
  n.number("amplitude_entry_mps", w.sine.amplitude_entry_mps, at_least(0.0));
  n.number("amplitude_chute_mps", w.sine.amplitude_chute_mps, at_least(0.0));
  n.number("wavelength_m", w.sine.wavelength_m, greater_than(0.0));
  n.number("phase_deg", w.sine.phase_deg, any_value());
  n.number("direction_deg", w.sine.direction_deg, any_value());
}

void read_mach_sine(Section s, MachSine& m) {
  s.number("amplitude", m.amplitude, within(0.0, 0.5));
  s.number("wavelength_mach", m.wavelength_mach, greater_than(0.0));
  s.number("phase_deg", m.phase_deg, any_value());
}

void read_aerodynamics(Section s, Aerodynamics& a) {
  table_path(s, "table", a.table);
  s.number("cd_scale", a.cd_scale, within(0.5, 1.5));
  s.number("cl_scale", a.cl_scale, within(0.5, 1.5));
  read_mach_sine(s.section("cd_sine", {"amplitude", "wavelength_mach", "phase_deg"}), a.cd_sine);
  read_mach_sine(s.section("cl_sine", {"amplitude", "wavelength_mach", "phase_deg"}), a.cl_sine);
}

void read_perturbations(Section s, Perturbations& p) {
  s.number("altitude_m", p.altitude_m, any_value());
  s.number("longitude_deg", p.longitude_deg, any_value());
  s.number("latitude_deg", p.latitude_deg, any_value());
  s.number("velocity_mps", p.velocity_mps, any_value());
  s.number("flight_path_deg", p.flight_path_deg, any_value());
  s.number("heading_deg", p.heading_deg, any_value());
  s.number("mass_kg", p.mass_kg, any_value());
}

void read_navigation(Section s, Navigation& n) {
  s.number("altitude_noise_m", n.altitude_noise_m, at_least(0.0));
  s.number("position_noise_deg", n.position_noise_deg, at_least(0.0));
  s.number("velocity_noise_mps", n.velocity_noise_mps, at_least(0.0));
  s.number("angle_noise_deg", n.angle_noise_deg, at_least(0.0));
  Section e = s.section("ekf", {"enabled", "process_noise", "measurement_noise_mps2", "initial_variance"});
  e.boolean("enabled", n.ekf.enabled);
  e.number("process_noise", n.ekf.process_noise, at_least(0.0));
  e.number("measurement_noise_mps2", n.ekf.measurement_noise_mps2, greater_than(0.0));
  e.number("initial_variance", n.ekf.initial_variance, at_least(0.0));
}

void read_attitude(Section s, Attitude& a) {
  s.number("kp", a.kp, at_least(0.0));
  s.number("ki", a.ki, at_least(0.0));
  s.number("kd", a.kd, at_least(0.0));
  s.number("max_rate_deg_s", a.max_rate_deg_s, greater_than(0.0));
  s.number("max_accel_deg_s2", a.max_accel_deg_s2, greater_than(0.0));
  s.number("initial_bank_deg", a.initial_bank_deg, kBank);
  s.choice("reversal", a.reversal, reversal_path_names());
}

// bank_deg: a number, or a list of [time_s, bank_deg] pairs with increasing times.
void read_open_loop(Section s, OpenLoop& o) {
  const YAML::Node* v = s.value("bank_deg");
  if (!v) return;
  std::string path = s.path_of("bank_deg");
  if (!v->IsSequence()) {
    o.constant_bank_deg = s.number_at(*v, s.value_place("bank_deg"), path, kBank);
    o.schedule.clear();
    return;
  }
  if (v->size() == 0) s.fail("bank_deg", "needs at least one [time_s, bank_deg] pair");
  o.schedule.clear();
  for (size_t i = 0; i < v->size(); ++i) {
    YAML::Node pair = (*v)[i];
    std::string ip = path + "[" + std::to_string(i) + "]";
    Place at = place_of(pair.Mark());
    if (!pair.IsSequence() || pair.size() != 2)
      s.context().fail(at, ip, "expected a [time_s, bank_deg] pair, got " + describe(pair));
    BankPoint b;
    b.time_s = s.number_at(pair[0], place_of(pair[0].Mark()), ip + "[0]", at_least(0.0));
    b.bank_deg = s.number_at(pair[1], place_of(pair[1].Mark()), ip + "[1]", kBank);
    if (!o.schedule.empty() && !(b.time_s > o.schedule.back().time_s))
      s.context().fail(place_of(pair[0].Mark()), ip + "[0]",
                       "times must increase, got " + format_number(b.time_s) + " after " +
                           format_number(o.schedule.back().time_s));
    o.schedule.push_back(b);
  }
}

void read_tracking(Section s, Tracking& t) {
  s.number("rate_hz", t.rate_hz, greater_than(0.0));
  s.boolean("drag_feedback", t.drag_feedback);
  // The allowed names come from the drag tracker (docs/drag_tracking.md) through LoadOptions.
  const std::vector<std::string>& names = s.context().tracking_names();
  Section p = names.empty() ? s.free_section("parameters") : s.section("parameters", names);
  t.parameters.clear();
  for (const std::string& k : p.keys()) {
    double v = 0.0;
    p.number(k, v, any_value());
    t.parameters[k] = v;
  }
  if (!t.drag_feedback && t.parameters.count("engage_drag_mps2"))
    s.fail("drag_feedback", "false never engages the feedback; parameters.engage_drag_mps2 would be ignored, remove one of them");
}

void read_guidance(Section s, Guidance& g) {
  s.choice("target", g.target, guidance_target_names());
  s.section("leon2", {"on_guest_loss"}).choice("on_guest_loss", g.leon2.on_guest_loss, guest_loss_names());
  Section u = s.section("trajectory_update",
                        {"mode", "period_s", "latency_s", "catalog", "fixed_reference", "asynchronous",
                         "sensitivity", "predictor_corrector"});
  TrajectoryUpdate& t = g.trajectory_update;
  u.choice("mode", t.mode, update_mode_names());
  u.number("period_s", t.period_s, greater_than(0.0));
  u.number("latency_s", t.latency_s, greater_than(0.0));
  catalog_path(u, t.catalog);
  u.choice("fixed_reference", t.fixed_reference, fixed_reference_names());
  Section a = u.section("asynchronous", {"enabled", "position_error_km", "drag_error_fraction"});
  a.boolean("enabled", t.asynchronous.enabled);
  a.number("position_error_km", t.asynchronous.position_error_km, greater_than(0.0));
  a.number("drag_error_fraction", t.asynchronous.drag_error_fraction, greater_than(0.0));
  Section o = u.section("sensitivity", {"keep_reference_crossrange", "activate_bounds", "partial_steps",
                                        "predictor_corrector_fallback"});
  o.boolean("keep_reference_crossrange", t.sensitivity.keep_reference_crossrange);
  o.boolean("activate_bounds", t.sensitivity.activate_bounds);
  o.boolean("partial_steps", t.sensitivity.partial_steps);
  o.boolean("predictor_corrector_fallback", t.sensitivity.predictor_corrector_fallback);
  if (t.sensitivity.predictor_corrector_fallback && g.target == GuidanceTarget::Leon2Qemu)
    o.fail("predictor_corrector_fallback",
           "true is not available with guidance.target leon2-qemu: the guest runs Theta only (the predictor-corrector is host code)");
  Section p = u.section("predictor_corrector",
                        {"step_s", "max_iterations", "tolerance_km", "factor_gain"});
  p.number("step_s", t.predictor_corrector.step_s, above_up_to(0.0, 10.0));
  p.unsigned_integer("max_iterations", t.predictor_corrector.max_iterations, 1, 100);
  p.number("tolerance_km", t.predictor_corrector.tolerance_km, greater_than(0.0));
  p.number("factor_gain", t.predictor_corrector.factor_gain, above_up_to(0.0, 1.0));
  read_open_loop(s.section("open_loop", {"bank_deg"}), g.open_loop);
  read_tracking(s.section("tracking", {"rate_hz", "drag_feedback", "parameters"}), g.tracking);
}

void read_simulation(Section s, Simulation& m) {
  s.number("rate_hz", m.rate_hz, greater_than(0.0));
  s.number("rtol", m.rtol, Range{0.0, 1.0, true, true});
  s.number("atol", m.atol, greater_than(0.0));
  s.number("realtime_factor", m.realtime_factor, at_least(0.0));
}

void read_transport(Section s, Transport& t) {
  if (const YAML::Node* v = s.value("domain_id")) {
    if (v->IsScalar() && v->Scalar() == "auto") {
      t.domain_id.reset();
    } else {
      if (!v->IsScalar() || v->Tag() == "!" || !parse_unsigned(v->Scalar()) || *parse_unsigned(v->Scalar()) > 232)
        s.fail("domain_id", "must be auto or an integer in [0, 232], got " + describe(*v));
      t.domain_id = static_cast<uint32_t>(*parse_unsigned(v->Scalar()));
    }
  }
  ipv4_list(s, "interfaces", t.interfaces);
  ipv4_list(s, "peers", t.peers);
  s.number("timeout_s", t.timeout_s, greater_than(0.0));
}

void read_output(Section s, Output& o, const std::string& name) {
  o.dir = "out/" + name;
  s.string("dir", o.dir);
  if (o.dir.empty()) s.fail("dir", "must not be empty");
  s.string("record", o.record);
}

}  // namespace

Scenario read_sections(Context& ctx, const YAML::Node& root, const std::string& default_name) {
  Section top(ctx, root, Place{1, 1}, "",
              {"name", "seed", "entry", "target", "stop", "planet", "vehicle", "atmosphere", "wind",
               "aerodynamics", "perturbations", "imu", "navigation", "attitude", "guidance", "simulation",
               "transport", "output"});
  Scenario s;
  s.name = default_name;
  top.string("name", s.name);
  if (!valid_name(s.name))
    top.fail("name", "must be letters, digits, '_', '-' or '.' (it names the output folder), got '" + shorten(s.name) + "'");
  top.unsigned_integer("seed", s.seed, 0, UINT64_MAX);
  read_entry(top.section("entry", {"altitude_m", "longitude_deg", "latitude_deg", "velocity_mps", "flight_path_deg",
                                   "heading_deg"}),
             s.entry);
  read_target(top.section("target", {"altitude_m", "longitude_deg", "latitude_deg", "velocity_mps"}), s.target);
  read_stop(top.section("stop", {"energy_jkg", "altitude_floor_m", "max_time_s"}), s.stop);
  Section planet = top.section("planet", {"rotation", "j2"});
  planet.boolean("rotation", s.planet.rotation);
  planet.boolean("j2", s.planet.j2);
  Section vehicle = top.section("vehicle", {"mass_kg", "reference_area_m2", "nose_radius_m"});
  vehicle.number("mass_kg", s.vehicle.mass_kg, greater_than(0.0));
  vehicle.number("reference_area_m2", s.vehicle.reference_area_m2, greater_than(0.0));
  vehicle.number("nose_radius_m", s.vehicle.nose_radius_m, greater_than(0.0));
  read_atmosphere(top.section("atmosphere", {"table", "variant", "blend", "density_sine"}), s.atmosphere);
  read_wind(top.section("wind", {"model", "north_mps", "east_mps", "table", "sine"}), s.wind);
  read_aerodynamics(top.section("aerodynamics", {"table", "cd_scale", "cl_scale", "cd_sine", "cl_sine"}),
                    s.aerodynamics);
  read_perturbations(top.section("perturbations", {"altitude_m", "longitude_deg", "latitude_deg", "velocity_mps",
                                                   "flight_path_deg", "heading_deg", "mass_kg"}),
                     s.perturbations);
  Section imu = top.section("imu", {"drag_noise_mps2", "lift_noise_mps2"});
  imu.number("drag_noise_mps2", s.imu.drag_noise_mps2, at_least(0.0));
  imu.number("lift_noise_mps2", s.imu.lift_noise_mps2, at_least(0.0));
  read_navigation(top.section("navigation", {"altitude_noise_m", "position_noise_deg", "velocity_noise_mps",
                                             "angle_noise_deg", "ekf"}),
                  s.navigation);
  read_attitude(top.section("attitude", {"kp", "ki", "kd", "max_rate_deg_s", "max_accel_deg_s2", "initial_bank_deg",
                                         "reversal"}),
                s.attitude);
  read_guidance(top.section("guidance", {"target", "leon2", "trajectory_update", "open_loop", "tracking"}), s.guidance);
  read_simulation(top.section("simulation", {"rate_hz", "rtol", "atol", "realtime_factor"}), s.simulation);
  read_transport(top.section("transport", {"domain_id", "interfaces", "peers", "timeout_s"}), s.transport);
  read_output(top.section("output", {"dir", "record"}), s.output, s.name);
  return s;
}

}  // namespace gnc::scenario::detail
