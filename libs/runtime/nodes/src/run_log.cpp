#include "gnc/nodes/run_log.hpp"

#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "gnc/models/constants.hpp"

namespace gnc::nodes {

namespace {
constexpr double kRad = 180.0 / models::kPi;

void put(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}
}  // namespace

void RunLog::add(const LogRow& r) {
  rows_.push_back(r);
  peaks_.heat_flux_kw_m2 = std::max(peaks_.heat_flux_kw_m2, r.truth.heat_flux_wm2 / 1000.0);
  peaks_.dynamic_pressure_kpa = std::max(peaks_.dynamic_pressure_kpa, r.truth.dynamic_pressure_pa / 1000.0);
  peaks_.load_factor_g = std::max(peaks_.load_factor_g, r.truth.load_factor_g);
}

std::string RunLog::csv() const {
  std::string out =
      "time_s,altitude_m,longitude_deg,latitude_deg,velocity_mps,flight_path_deg,heading_deg,"
      "bank_cmd_deg,bank_deg,drag_mps2,lift_mps2,energy_jkg,heat_flux_kw_m2,dynamic_pressure_pa,"
      "load_factor_g,"
      "nav_altitude_m,nav_longitude_deg,nav_latitude_deg,nav_velocity_mps,nav_flight_path_deg,"
      "nav_heading_deg,nav_energy_jkg,nav_drag_mps2,nav_lift_mps2,nav_lift_factor,nav_drag_factor,"
      "nav_mass_factor,"
      "tick,mach,density_kgm3,bank_rate_dps,drag_ref_mps2,drag_error_mps2,lod_cmd,ref_seq,reversals\n";
  out.reserve(rows_.size() * 600);
  for (const LogRow& r : rows_) {
    const msg::TruthState& t = r.truth;
    const msg::NavEstimate& n = r.nav;
    const msg::BankCommand& c = r.command;
    const double cols[] = {t.time_s, t.altitude_m, t.longitude_rad * kRad, t.latitude_rad * kRad,
                           t.velocity_mps, t.flight_path_rad * kRad, t.heading_rad * kRad,
                           c.bank_cmd_rad * kRad, t.bank_rad * kRad, t.drag_mps2, t.lift_mps2,
                           t.energy_jkg, t.heat_flux_wm2 / 1000.0, t.dynamic_pressure_pa, t.load_factor_g,
                           n.altitude_m, n.longitude_rad * kRad, n.latitude_rad * kRad, n.velocity_mps,
                           n.flight_path_rad * kRad, n.heading_rad * kRad, n.energy_jkg, n.drag_mps2,
                           n.lift_mps2, n.lift_factor, n.drag_factor, n.mass_factor,
                           static_cast<double>(t.tick), t.mach, t.density_kgm3, t.bank_rate_rps * kRad,
                           c.drag_ref_mps2, c.drag_error_mps2, c.lod_cmd, static_cast<double>(c.ref_seq),
                           static_cast<double>(c.reversals)};
    bool first = true;
    for (double v : cols) {
      if (!first) out += ',';
      first = false;
      put(out, v);
    }
    out += '\n';
  }
  return out;
}

std::string summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["status"] = s.result.status == msg::RunStatus::Completed ? "completed" : "failed";
  j["message"] = s.result.message;
  j["terminal"] = {{"time_s", s.result.time_s},
                   {"altitude_m", s.result.altitude_m},
                   {"longitude_deg", s.result.longitude_rad * kRad},
                   {"latitude_deg", s.result.latitude_rad * kRad},
                   {"velocity_mps", s.result.velocity_mps},
                   {"dynamic_pressure_pa", s.result.dynamic_pressure_pa}};
  j["miss"] = {{"horizontal_km", s.miss.horizontal_km},
               {"downrange_km", s.miss.downrange_km},
               {"crossrange_km", s.miss.crossrange_km},
               {"altitude_km", s.miss.altitude_km}};
  j["peaks"] = {{"heat_flux_kw_m2", s.peaks.heat_flux_kw_m2},
                {"dynamic_pressure_kpa", s.peaks.dynamic_pressure_kpa},
                {"load_factor_g", s.peaks.load_factor_g}};
  j["guidance"] = {{"ticks", s.ticks}, {"reversals", s.reversals}, {"references", s.references},
                   {"references_flown", s.references_flown}};
  // Sensitivity updates (docs/two_dof.md "Update outcomes"): counts by Theta outcome; their sum
  // is updates_accepted + updates_rejected.
  nlohmann::ordered_json outcomes = nlohmann::ordered_json::object();
  for (const auto& [reason, n] : s.updates.outcomes) outcomes[reason] = n;
  j["guidance"]["updates_accepted"] = s.updates.accepted;
  j["guidance"]["updates_rejected"] = s.updates.rejected;
  j["guidance"]["update_outcomes"] = outcomes;
  j["guidance"]["tau_last"] = s.updates.tau_last;
  j["guidance"]["tau_last_accepted"] = s.updates.tau_last_accepted;
  j["guidance"]["tick_last_accepted"] = s.updates.tick_last_accepted;
  return j.dump(2) + "\n";
}

RunSummary parse_summary_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  RunSummary s;
  s.scenario = j.at("scenario").get<std::string>();
  s.result.status = j.at("status") == "completed" ? msg::RunStatus::Completed : msg::RunStatus::Failed;
  s.result.message = j.at("message").get<std::string>();
  const auto& t = j.at("terminal");
  s.result.time_s = t.at("time_s");
  s.result.altitude_m = t.at("altitude_m");
  s.result.longitude_rad = t.at("longitude_deg").get<double>() / kRad;
  s.result.latitude_rad = t.at("latitude_deg").get<double>() / kRad;
  s.result.velocity_mps = t.at("velocity_mps");
  s.result.dynamic_pressure_pa = t.at("dynamic_pressure_pa");
  const auto& m = j.at("miss");
  s.miss = {m.at("horizontal_km"), m.at("downrange_km"), m.at("crossrange_km"), m.at("altitude_km")};
  const auto& p = j.at("peaks");
  s.peaks = {p.at("heat_flux_kw_m2"), p.at("dynamic_pressure_kpa"), p.at("load_factor_g")};
  const auto& g = j.at("guidance");
  s.ticks = g.at("ticks");
  s.result.ticks = s.ticks;
  s.reversals = g.at("reversals");
  s.references = g.at("references");
  s.references_flown = g.value("references_flown", 0u);  // absent in summaries of older runs
  s.updates.accepted = g.value("updates_accepted", 0u);  // the update keys: absent in older run logs
  s.updates.rejected = g.value("updates_rejected", 0u);
  if (g.contains("update_outcomes"))
    for (const auto& [reason, n] : g.at("update_outcomes").items()) s.updates.outcomes[reason] = n.get<unsigned>();
  s.updates.tau_last = g.value("tau_last", -1.0);
  s.updates.tau_last_accepted = g.value("tau_last_accepted", -1.0);
  s.updates.tick_last_accepted = g.value("tick_last_accepted", 0u);
  return s;
}

}  // namespace gnc::nodes
