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

struct Columns {
  std::vector<std::vector<double>> values;  // one vector per requested column
  std::vector<long> lines;                  // file line of each row
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read file");
  return text.str();
}

// Reads the named columns of a CSV text with a header line.
Columns read_columns(const std::string& text, const std::string& path, const std::vector<std::string>& names) {
  std::istringstream in(text);
  Columns out;
  std::vector<std::vector<double>>& cols = out.values;
  cols.resize(names.size());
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
    out.lines.push_back(number);
  }
  if (!header) throw std::runtime_error(path + ": empty file (header line required)");
  return out;
}

// Row checks with file lines: first column strictly increasing, the listed columns > 0.
void check_rows(const std::string& path, const Columns& c, const std::vector<std::string>& names,
                const std::vector<std::size_t>& positive) {
  const std::vector<double>& x = c.values[0];
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) fail(path, c.lines[i], "column " + names[0] + ": not strictly increasing");
  for (std::size_t k : positive)
    for (std::size_t i = 0; i < c.values[k].size(); ++i)
      if (!(c.values[k][i] > 0.0)) fail(path, c.lines[i], "column " + names[k] + ": must be > 0");
}

}  // namespace

AtmosphereTable load_atmosphere_csv(const std::string& path) { return parse_atmosphere_csv(read_file(path), path); }

AeroTable load_aero_csv(const std::string& path) { return parse_aero_csv(read_file(path), path); }

AtmosphereTable parse_atmosphere_csv(const std::string& text, const std::string& path) {
  const std::vector<std::string> names = {"altitude_m", "density_kgm3", "sound_speed_mps"};
  const Columns cols = read_columns(text, path, names);
  check_rows(path, cols, names, {1, 2});
  const auto& c = cols.values;
  AtmosphereTable t;
  std::string error;
  if (!t.fit(c[0], c[1], c[2], &error)) throw std::runtime_error(path + ": " + error);
  return t;
}

AeroTable parse_aero_csv(const std::string& text, const std::string& path) {
  const std::vector<std::string> names = {"mach", "cd", "cl"};
  const Columns cols = read_columns(text, path, names);
  check_rows(path, cols, names, {1});
  const auto& c = cols.values;
  AeroTable t;
  std::string error;
  if (!t.fit(c[0], c[1], c[2], &error)) throw std::runtime_error(path + ": " + error);
  return t;
}

}  // namespace gnc::models
