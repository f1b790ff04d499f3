#include "gnc/sim/wind_profile.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace gnc::sim {

WindProfile::WindProfile(std::vector<WindPoint> table) : table_(std::move(table)) {
  for (std::size_t i = 1; i < table_.size(); ++i)
    if (!(table_[i].altitude_m > table_[i - 1].altitude_m))
      throw std::invalid_argument("wind table: altitudes must increase strictly (row " + std::to_string(i + 1) + ")");
}

WindProfile WindProfile::constant(double north_mps, double east_mps) {
  return WindProfile({{0.0, north_mps, east_mps}});
}

WindProfile WindProfile::sine(const WindSineProfile& p) {
  if (!(p.wavelength_m > 0.0)) throw std::invalid_argument("wind sine: wavelength must be > 0");
  WindProfile w;
  w.sine_ = true;
  w.sine_profile_ = p;
  return w;
}

WindProfile WindProfile::load_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open wind table");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read wind table");
  return parse_csv(text.str(), path);
}

WindProfile WindProfile::parse_csv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::map<std::string, int> col;
  std::vector<WindPoint> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t\r");
      const auto e = cell.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    return out;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const auto cells = split(line);
    if (col.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) col[cells[i]] = static_cast<int>(i);
      for (const char* name : {"altitude_m", "north_mps", "east_mps"})
        if (!col.count(name))
          throw std::runtime_error(path + ":" + std::to_string(line_no) + ": header lacks column " + name);
      continue;
    }
    WindPoint p{};
    double* dst[3] = {&p.altitude_m, &p.north_mps, &p.east_mps};
    const char* names[3] = {"altitude_m", "north_mps", "east_mps"};
    for (int k = 0; k < 3; ++k) {
      const int c = col[names[k]];
      std::size_t used = 0;
      try {
        if (c >= static_cast<int>(cells.size())) throw std::invalid_argument("missing");
        *dst[k] = std::stod(cells[c], &used);
        if (used != cells[c].size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column " + names[k] + ": not a number");
      }
    }
    if (!rows.empty() && !(p.altitude_m > rows.back().altitude_m))
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": column altitude_m: must increase strictly");
    rows.push_back(p);
  }
  if (rows.empty()) throw std::runtime_error(path + ": wind table has no rows");
  return WindProfile(std::move(rows));
}

}  // namespace gnc::sim
