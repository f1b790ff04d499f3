#include "gnc/campaign/case_row.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace gnc::campaign {

namespace {

// The numeric columns between `status` and `message`, in order.
const char* const kNumberColumns[] = {
    "d_altitude_m", "d_longitude_deg", "d_latitude_deg", "d_velocity_mps", "d_flight_path_deg",
    "d_heading_deg", "d_mass_kg", "atm_blend", "atm_amplitude_entry", "atm_amplitude_chute",
    "atm_wavelength_m", "atm_phase_deg", "cd_amplitude", "cd_wavelength_mach", "cd_phase_deg",
    "cl_amplitude", "cl_wavelength_mach", "cl_phase_deg", "wind_amplitude_entry_mps",
    "wind_amplitude_chute_mps", "wind_wavelength_m", "wind_phase_deg", "wind_direction_deg",
    "horizontal_km", "downrange_km", "crossrange_km", "altitude_km", "velocity_error_mps", "terminal_course_deg",
    "time_s",
    "chute_q_pa", "chute_q_target_pa", "chute_q_limit_pa", "chute_mach", "peak_heat_flux_kw_m2",
    "peak_dynamic_pressure_kpa", "peak_load_factor_g",
    "ticks",
    "reversals", "references", "references_flown", "updates_accepted", "updates_rejected", "tau_last_accepted"};
constexpr size_t kNumbers = sizeof(kNumberColumns) / sizeof(kNumberColumns[0]);

// The integer columns as doubles while a row is written or read.
struct Counts {
  double ticks = 0, reversals = 0, references = 0, flown = 0, accepted = 0, rejected = 0;
  explicit Counts(const CaseRow& r)
      : ticks(r.ticks), reversals(r.reversals), references(r.references), flown(r.references_flown),
        accepted(r.updates_accepted), rejected(r.updates_rejected) {}
  void store(CaseRow& r) const {
    r.ticks = static_cast<uint32_t>(ticks);
    r.reversals = static_cast<int32_t>(reversals);
    r.references = static_cast<uint32_t>(references);
    r.references_flown = static_cast<uint32_t>(flown);
    r.updates_accepted = static_cast<uint32_t>(accepted);
    r.updates_rejected = static_cast<uint32_t>(rejected);
  }
};

std::vector<double*> number_fields(CaseRow& r, Counts& n) {
  Dispersion& d = r.dispersion;
  scenario::Perturbations& p = d.perturbations;
  return {&p.altitude_m, &p.longitude_deg, &p.latitude_deg, &p.velocity_mps, &p.flight_path_deg,
          &p.heading_deg, &p.mass_kg, &d.atmosphere_blend, &d.density_sine.amplitude_entry,
          &d.density_sine.amplitude_chute, &d.density_sine.wavelength_m, &d.density_sine.phase_deg,
          &d.cd_sine.amplitude, &d.cd_sine.wavelength_mach, &d.cd_sine.phase_deg, &d.cl_sine.amplitude,
          &d.cl_sine.wavelength_mach, &d.cl_sine.phase_deg, &d.wind_sine.amplitude_entry_mps,
          &d.wind_sine.amplitude_chute_mps, &d.wind_sine.wavelength_m, &d.wind_sine.phase_deg,
          &d.wind_sine.direction_deg,
          &r.miss.horizontal_km, &r.miss.downrange_km, &r.miss.crossrange_km, &r.miss.altitude_km,
          &r.velocity_error_mps, &r.terminal_course_deg, &r.time_s, &r.chute_q_pa, &r.chute_q_target_pa,
          &r.chute_q_limit_pa, &r.chute_mach, &r.peaks.heat_flux_kw_m2,
          &r.peaks.dynamic_pressure_kpa, &r.peaks.load_factor_g, &n.ticks, &n.reversals, &n.references, &n.flown,
          &n.accepted, &n.rejected, &r.tau_last_accepted};
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A message is one CSV field: quoted, inner quotes doubled, line breaks as spaces.
std::string quote(const std::string& m) {
  std::string q = "\"";
  for (char c : m) {
    if (c == '"') q += "\"\"";
    else if (c == '\n' || c == '\r') q += ' ';
    else q += c;
  }
  return q + "\"";
}

// Names the first column that differs from this version's header (e.g. a campaign written by an
// older version with other dispersion columns).
std::string header_mismatch(const std::string& line) {
  std::istringstream got(line), want(csv_header());
  std::string g, w;
  for (int column = 1;; ++column) {
    const bool more_g = static_cast<bool>(std::getline(got, g, ','));
    const bool more_w = static_cast<bool>(std::getline(want, w, ','));
    if (!more_w) w.clear();
    if (!w.empty() && w.back() == '\n') w.pop_back();
    if (!more_g && !more_w) break;
    if (!more_g || !more_w || g != w)
      return "not a cases.csv header of this version: column " + std::to_string(column) + " is '" +
             (more_g ? g : "") + "', expected '" + w + "'";
  }
  return "not a cases.csv header";
}

}  // namespace

bool CaseRow::constraint_violated() const {
  return completed && (peaks.heat_flux_kw_m2 > kHeatFluxLimitKwM2 ||
                       peaks.dynamic_pressure_kpa > kDynamicPressureLimitKpa || peaks.load_factor_g > kLoadFactorLimitG);
}

void set_outcome(CaseRow& row, const nodes::RunSummary& s, double target_velocity_mps) {
  row.completed = s.result.status == msg::RunStatus::Completed;
  row.miss = s.miss;
  row.velocity_error_mps = s.result.velocity_mps - target_velocity_mps;
  row.time_s = s.result.time_s;
  row.chute_q_pa = s.result.dynamic_pressure_pa;
  row.peaks = s.peaks;
  row.ticks = s.ticks;
  row.reversals = s.reversals;
  row.references = s.references;
  row.references_flown = s.references_flown;
  row.updates_accepted = s.updates.accepted;
  row.updates_rejected = s.updates.rejected;
  row.tau_last_accepted = s.updates.tau_last_accepted;
  row.message = s.result.message;
}

std::string csv_header() {
  std::string h = "case,mode,seed,status";
  for (const char* c : kNumberColumns) h += std::string(",") + c;
  return h + ",message\n";
}

std::string csv_row(const CaseRow& r) {
  CaseRow c = r;
  Counts n(r);
  std::string line = std::to_string(r.index) + "," + r.mode + "," + std::to_string(r.seed) + "," +
                     (r.completed ? "completed" : "failed");
  for (double* v : number_fields(c, n)) line += "," + number(*v);
  return line + "," + quote(r.message) + "\n";
}

std::vector<CaseRow> parse_cases_csv(const std::string& text, const std::string& file_name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(file_name + ":1: not a cases.csv header (empty file)");
  if (line + "\n" != csv_header()) throw std::invalid_argument(file_name + ":1: " + header_mismatch(line));
  std::vector<CaseRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    auto bad = [&](const std::string& what) { return std::invalid_argument(file_name + ":" + std::to_string(n) + ": " + what); };
    const size_t q = line.find(",\"");
    if (q == std::string::npos || line.back() != '"') throw bad("missing the quoted message field");
    std::vector<std::string> f;
    std::string cell;
    std::istringstream cells(line.substr(0, q));
    while (std::getline(cells, cell, ',')) f.push_back(cell);
    if (f.size() != 4 + kNumbers) throw bad("expected " + std::to_string(5 + kNumbers) + " fields");
    CaseRow r;
    char* end = nullptr;
    r.index = std::strtoull(f[0].c_str(), &end, 10);
    if (f[0].empty() || *end) throw bad("case: not an integer: " + f[0]);
    r.mode = f[1];
    r.seed = std::strtoull(f[2].c_str(), &end, 10);
    if (f[2].empty() || *end) throw bad("seed: not an integer: " + f[2]);
    if (f[3] != "completed" && f[3] != "failed") throw bad("status: expected completed or failed, got " + f[3]);
    r.completed = f[3] == "completed";
    Counts counts(r);
    const std::vector<double*> fields = number_fields(r, counts);
    for (size_t i = 0; i < kNumbers; ++i) {
      *fields[i] = std::strtod(f[4 + i].c_str(), &end);
      if (f[4 + i].empty() || *end) throw bad(std::string(kNumberColumns[i]) + ": not a number: " + f[4 + i]);
    }
    counts.store(r);
    const std::string m = line.substr(q + 2, line.size() - q - 3);
    for (size_t i = 0; i < m.size(); ++i) {
      r.message += m[i];
      if (m[i] == '"' && i + 1 < m.size() && m[i + 1] == '"') ++i;
    }
    rows.push_back(r);
  }
  return rows;
}

std::string preparation_csv(const std::vector<PreparationTime>& p) {
  std::string out = "case,mode,wall_s\n";
  for (const PreparationTime& t : p) out += std::to_string(t.index) + "," + t.mode + "," + number(t.wall_s) + "\n";
  return out;
}

std::vector<PreparationTime> parse_preparation_csv(const std::string& text, const std::string& file_name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "case,mode,wall_s")
    throw std::invalid_argument(file_name + ":1: expected the header case,mode,wall_s");
  std::vector<PreparationTime> out;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const size_t a = line.find(','), b = line.rfind(',');
    PreparationTime t;
    char* end = nullptr;
    const std::string k = line.substr(0, a), w = b == std::string::npos ? "" : line.substr(b + 1);
    t.index = std::strtoull(k.c_str(), &end, 10);
    const bool k_ok = a != std::string::npos && !k.empty() && !*end;
    t.wall_s = std::strtod(w.c_str(), &end);
    if (!k_ok || a == b || w.empty() || *end)
      throw std::invalid_argument(file_name + ":" + std::to_string(n) + ": expected case,mode,wall_s");
    t.mode = line.substr(a + 1, b - a - 1);
    out.push_back(t);
  }
  return out;
}

}  // namespace gnc::campaign
