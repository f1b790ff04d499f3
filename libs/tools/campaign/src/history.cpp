#include "gnc/campaign/history.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace gnc::campaign {

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double number(const std::string& s, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end) throw std::invalid_argument(where + ": malformed number '" + s + "'");
  return v;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

// Index of each history column in the header of a trajectory.csv.
std::array<size_t, kHistoryColumns> column_index(const std::string& header) {
  const std::vector<std::string> names = fields(header);
  std::array<size_t, kHistoryColumns> idx{};
  for (int c = 0; c < kHistoryColumns; ++c) {
    size_t i = 0;
    while (i < names.size() && names[i] != history_column_names()[c]) ++i;
    if (i == names.size())
      throw std::invalid_argument(std::string("trajectory.csv: no column ") + history_column_names()[c]);
    idx[c] = i;
  }
  return idx;
}

}  // namespace

const std::array<const char*, kHistoryColumns>& history_column_names() {
  static const std::array<const char*, kHistoryColumns> names = {
      "time_s", "altitude_m", "longitude_deg", "latitude_deg", "velocity_mps", "flight_path_deg", "heading_deg",
      "bank_deg", "heat_flux_kw_m2", "dynamic_pressure_pa", "load_factor_g"};
  return names;
}

History decimate_trajectory(const std::string& trajectory_csv, double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("decimate_trajectory: period must be positive");
  const std::vector<std::string> ls = lines(trajectory_csv);
  if (ls.empty()) throw std::invalid_argument("trajectory.csv: empty");
  const std::array<size_t, kHistoryColumns> idx = column_index(ls[0]);
  History h;
  double t0 = 0.0;
  long next = 0;  // index of the next sampling instant t0 + next * period
  for (size_t l = 1; l < ls.size(); ++l) {
    const std::vector<std::string> f = fields(ls[l]);
    const std::string where = "trajectory.csv:" + std::to_string(l + 1);
    if (f.size() <= idx[kTime]) throw std::invalid_argument(where + ": too few columns");
    const double t = number(f[idx[kTime]], where);
    if (l == 1) t0 = t;
    const bool last = l + 1 == ls.size();
    if (!(t >= t0 + static_cast<double>(next) * period_s) && !last) continue;
    while (t >= t0 + static_cast<double>(next) * period_s) ++next;
    for (int c = 0; c < kHistoryColumns; ++c) {
      if (f.size() <= idx[c]) throw std::invalid_argument(where + ": too few columns");
      h.columns[c].push_back(number(f[idx[c]], where));
    }
  }
  return h;
}

double terminal_value(const std::string& trajectory_csv, const std::string& column) {
  const std::vector<std::string> ls = lines(trajectory_csv);
  if (ls.size() < 2) throw std::invalid_argument("trajectory.csv: no rows");
  const std::vector<std::string> names = fields(ls[0]);
  size_t i = 0;
  while (i < names.size() && names[i] != column) ++i;
  if (i == names.size()) throw std::invalid_argument("trajectory.csv: no column " + column);
  const std::vector<std::string> f = fields(ls.back());
  const std::string where = "trajectory.csv:" + std::to_string(ls.size());
  if (f.size() <= i) throw std::invalid_argument(where + ": too few columns");
  return number(f[i], where);
}

std::string histories_csv(const std::vector<History>& hs) {
  std::string out = "case,mode";
  for (const char* n : history_column_names()) out += std::string(",") + n;
  out += '\n';
  char buf[40];
  for (const History& h : hs)
    for (size_t i = 0; i < h.size(); ++i) {
      out += std::to_string(h.index) + "," + h.mode;
      for (int c = 0; c < kHistoryColumns; ++c) {
        std::snprintf(buf, sizeof buf, ",%.10g", h.columns[c][i]);
        out += buf;
      }
      out += '\n';
    }
  return out;
}

std::vector<History> parse_histories_csv(const std::string& text, const std::string& file_name) {
  const std::vector<std::string> ls = lines(text);
  std::string header = "case,mode";
  for (const char* n : history_column_names()) header += std::string(",") + n;
  if (ls.empty() || ls[0] != header) throw std::invalid_argument(file_name + ":1: expected the header " + header);
  std::vector<History> out;
  for (size_t l = 1; l < ls.size(); ++l) {
    const std::string where = file_name + ":" + std::to_string(l + 1);
    const std::vector<std::string> f = fields(ls[l]);
    if (f.size() != 2 + kHistoryColumns)
      throw std::invalid_argument(where + ": expected " + std::to_string(2 + kHistoryColumns) + " fields");
    const double k = number(f[0], where);
    if (k < 0 || k != static_cast<double>(static_cast<uint64_t>(k)))
      throw std::invalid_argument(where + ": case must be a non-negative integer");
    if (out.empty() || out.back().index != static_cast<uint64_t>(k) || out.back().mode != f[1]) {
      out.emplace_back();
      out.back().index = static_cast<uint64_t>(k);
      out.back().mode = f[1];
    }
    for (int c = 0; c < kHistoryColumns; ++c) out.back().columns[c].push_back(number(f[2 + c], where));
  }
  return out;
}

}  // namespace gnc::campaign
