// CSV loaders for user atmosphere and aerodynamic tables (host only).
#include "gnc/models/csv_loaders.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gnc::models {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

[[noreturn]] void fail(const std::string& path, long line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

// Reads the named columns of a CSV file with a header line; one vector per column.
std::vector<std::vector<double>> read_columns(const std::string& path,
                                              const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::vector<std::vector<double>> cols(names.size());
  std::vector<std::size_t> index(names.size());
  bool header = false;
  std::size_t width = 0;
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (!header) {
      for (std::size_t k = 0; k < names.size(); ++k) {
        std::size_t j = 0;
        while (j < cells.size() && cells[j] != names[k]) ++j;
        if (j == cells.size()) fail(path, number, "header: missing column " + names[k]);
        index[k] = j;
      }
      width = cells.size();
      header = true;
      continue;
    }
    if (cells.size() != width)
      fail(path, number, "expected " + std::to_string(width) + " columns, got " +
                             std::to_string(cells.size()));
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string& c = cells[index[k]];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || errno == ERANGE)
        fail(path, number, "column " + names[k] + ": not a number: '" + c + "'");
      cols[k].push_back(v);
    }
  }
  if (!header) throw std::runtime_error(path + ": empty file (header line required)");
  return cols;
}

}  // namespace

AtmosphereTable load_atmosphere_csv(const std::string& path) {
  const auto c = read_columns(path, {"altitude_m", "density_kgm3", "sound_speed_mps"});
  AtmosphereTable t;
  std::string error;
  if (!t.fit(c[0], c[1], c[2], &error)) throw std::runtime_error(path + ": " + error);
  return t;
}

AeroTable load_aero_csv(const std::string& path) {
  const auto c = read_columns(path, {"mach", "cd", "cl"});
  AeroTable t;
  std::string error;
  if (!t.fit(c[0], c[1], c[2], &error)) throw std::runtime_error(path + ": " + error);
  return t;
}

}  // namespace gnc::models
