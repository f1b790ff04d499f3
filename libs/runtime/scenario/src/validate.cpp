#include "validate.hpp"

#include <cmath>

#include "gnc/scenario/derived.hpp"
#include "input_files.hpp"
#include "scalar_text.hpp"

namespace gnc::scenario::detail {
namespace {

class Checker {
 public:
  Checker(const Context& ctx) : ctx_(ctx) {}

  // The first of the keys the scenario gave (else the first key, reported at its nearest given
  // parent).
  std::string pick(std::initializer_list<const char*> keys) const {
    for (const char* k : keys)
      if (ctx_.given(k)) return k;
    return *keys.begin();
  }

  bool given(const std::string& key) const { return ctx_.given(key); }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const { ctx_.fail_key(key, message); }

  // The value's text, marked " (default)" when the scenario did not give the key.
  std::string value(const std::string& key, const std::string& text) const {
    return text + (ctx_.given(key) ? "" : " (default)");
  }

 private:
  const Context& ctx_;
};

// n if x is within 1e-9 (relative) of a whole number 1 <= n <= 2^53 (beyond it a double holds
// no count exactly, and n may not fit a long), else 0.
long whole_steps(double x) {
  double n = std::round(x);
  return n >= 1.0 && n <= 9007199254740992.0 && std::fabs(x - n) <= 1e-9 * n ? static_cast<long>(n) : 0;
}

std::string num(double v) { return format_number(v); }

// Rules between the keys of one section.
void check_sections(const Checker& c, const Scenario& s) {
  const Atmosphere& a = s.atmosphere;
  if (a.table != "builtin") {
    if (a.variant != AtmosphereVariant::Nominal) c.fail("atmosphere.variant", "applies to table: builtin only");
    if (a.blend != 0.0) c.fail("atmosphere.blend", "applies to table: builtin only");
  }
  if (a.variant != AtmosphereVariant::Nominal && c.given("atmosphere.blend"))
    c.fail("atmosphere.blend", std::string("cannot be combined with atmosphere.variant: ") + to_string(a.variant) +
                                   "; give one of them");
  const Wind& w = s.wind;
  const std::string model = std::string(" (model is ") + to_string(w.model) + ")";
  if (w.model != WindModel::Constant) {  // non-zero components would be silently ignored
    if (w.north_mps != 0.0) c.fail("wind.north_mps", "is used with wind.model: constant only" + model);
    if (w.east_mps != 0.0) c.fail("wind.east_mps", "is used with wind.model: constant only" + model);
  }
  if (w.model == WindModel::Table && w.table.empty())
    c.fail("wind.model", "table needs wind.table: a CSV file (altitude_m, north_mps, east_mps)");
  if (w.model != WindModel::Table && !w.table.empty())
    c.fail("wind.table", "is used with wind.model: table only" + model);
  if (w.model != WindModel::Sine && c.given("wind.sine"))
    c.fail("wind.sine", "is used with wind.model: sine only" + model);
  const Guidance& g = s.guidance;
  if (!g.external.empty() && g.target == GuidanceTarget::Leon2Qemu)
    c.fail("guidance.external", "cannot be combined with guidance.target leon2-qemu: the LEON2 guest plays the guidance "
                                "roles (give one of them)");
  if (!g.tracking.drag_feedback && g.tracking.parameters.engage_drag_mps2)
    c.fail("guidance.tracking.drag_feedback",
           "false never engages the feedback; parameters.engage_drag_mps2 would be ignored, remove one of them");
}

void check_timing(const Checker& c, const Scenario& s) {
  const double rate = s.simulation.rate_hz;
  const std::string step_text = " (" + num(1.0 / rate) + " s at simulation.rate_hz " + num(rate) + ")";
  const TrajectoryUpdate& u = s.guidance.trajectory_update;
  if (!whole_steps(u.period_s * rate))
    c.fail(c.pick({"guidance.trajectory_update.period_s", "simulation.rate_hz"}),
           "the trajectory-update period must be a whole number of simulation steps" + step_text + ", got " +
               c.value("guidance.trajectory_update.period_s", num(u.period_s) + " s"));
  if (u.latency_s * rate < 1.0 - 1e-9)
    c.fail(c.pick({"guidance.trajectory_update.latency_s", "simulation.rate_hz"}),
           "the trajectory-update latency must be at least one simulation step" + step_text + ", got " +
               c.value("guidance.trajectory_update.latency_s", num(u.latency_s) + " s"));
  if (!whole_steps(u.latency_s * rate))
    c.fail(c.pick({"guidance.trajectory_update.latency_s", "simulation.rate_hz"}),
           "the trajectory-update latency must be a whole number of simulation steps" + step_text + ", got " +
               c.value("guidance.trajectory_update.latency_s", num(u.latency_s) + " s"));
  if (!whole_steps(rate / s.guidance.tracking.rate_hz))
    c.fail(c.pick({"guidance.tracking.rate_hz", "simulation.rate_hz"}),
           "the tracking rate must divide simulation.rate_hz " + num(rate) + " into whole steps, got " +
               c.value("guidance.tracking.rate_hz", num(s.guidance.tracking.rate_hz) + " Hz"));
}

void check_states(const Checker& c, const Scenario& s) {
  const Entry e = perturbed_entry(s);
  if (!(e.altitude_m > 0.0 && e.altitude_m <= 200000.0))
    c.fail(c.pick({"perturbations.altitude_m", "entry.altitude_m"}),
           "entry altitude plus perturbation must be > 0 and <= 200000, got " + num(e.altitude_m) + " m");
  if (!(e.velocity_mps > 0.0))
    c.fail(c.pick({"perturbations.velocity_mps", "entry.velocity_mps"}),
           "entry velocity plus perturbation must be > 0, got " + num(e.velocity_mps) + " m/s");
  if (!(e.latitude_deg >= -90.0 && e.latitude_deg <= 90.0))
    c.fail(c.pick({"perturbations.latitude_deg", "entry.latitude_deg"}),
           "entry latitude plus perturbation must be in [-90, 90], got " + num(e.latitude_deg) + " deg");
  if (!(e.flight_path_deg >= -90.0 && e.flight_path_deg <= 90.0))
    c.fail(c.pick({"perturbations.flight_path_deg", "entry.flight_path_deg"}),
           "entry flight-path angle plus perturbation must be in [-90, 90], got " + num(e.flight_path_deg) + " deg");
  if (!(perturbed_mass_kg(s) > 0.0))
    c.fail(c.pick({"perturbations.mass_kg", "vehicle.mass_kg"}),
           "mass plus perturbation must be > 0, got " + num(perturbed_mass_kg(s)) + " kg");
  if (!(s.target.altitude_m < e.altitude_m))
    c.fail(c.pick({"target.altitude_m", "entry.altitude_m", "perturbations.altitude_m"}),
           "target altitude must be below the entry altitude " + num(e.altitude_m) + " m, got " +
               num(s.target.altitude_m) + " m");
  if (!(s.stop.altitude_floor_m < s.target.altitude_m))
    c.fail(c.pick({"stop.altitude_floor_m", "target.altitude_m"}),
           "the altitude floor must be below target.altitude_m " + num(s.target.altitude_m) + " m, got " +
               num(s.stop.altitude_floor_m) + " m");
  const double e0 = specific_energy_jkg(e.altitude_m, e.velocity_mps);
  if (!(stop_energy_jkg(s) < e0))
    c.fail(c.pick({"stop.energy_jkg", "target.velocity_mps", "target.altitude_m"}),
           "the stop energy " + num(stop_energy_jkg(s)) + " J/kg must be below the entry energy " + num(e0) +
               " J/kg");
}

}  // namespace

void validate(const Context& ctx, const Scenario& s) {
  Checker c(ctx);
  check_sections(c, s);
  check_timing(c, s);
  check_states(c, s);
  check_input_files(ctx, s);
}

}  // namespace gnc::scenario::detail
