// CSV tables for user atmosphere, aerodynamics and wind (host only).
#include "gnc/models/csv_loaders.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "gnc/input_file/input_file.hpp"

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

[[noreturn]] void fail(const std::string& name, long line, const std::string& what) {
  throw std::runtime_error(name + ":" + std::to_string(line) + ": " + what);
}

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string range_text(const TableColumn& c) {
  return std::string("must be ") + (c.min_excluded ? "> " : ">= ") + number_text(c.min) + " and <= " + number_text(c.max);
}

}  // namespace

const std::vector<TableColumn>& table_columns(TableKind kind) {
  // Mars from below the deepest basin to far above any entry interface; densities from the
  // surface (about 0.02 kg/m3) down; winds below 500 m/s.
  static const std::vector<TableColumn> atmosphere = {{"altitude_m", "m", -10000.0, 1.0e6, false},
                                                      {"density_kgm3", "kg/m3", 0.0, 10.0, true},
                                                      {"sound_speed_mps", "m/s", 0.0, 2000.0, true}};
  static const std::vector<TableColumn> aerodynamics = {
      {"mach", "", 0.0, 100.0, false}, {"cd", "", 0.0, 10.0, true}, {"cl", "", -10.0, 10.0, false}};
  static const std::vector<TableColumn> wind = {{"altitude_m", "m", -10000.0, 1.0e6, false},
                                                {"north_mps", "m/s", -500.0, 500.0, false},
                                                {"east_mps", "m/s", -500.0, 500.0, false}};
  switch (kind) {
    case TableKind::Atmosphere: return atmosphere;
    case TableKind::Aerodynamics: return aerodynamics;
    case TableKind::Wind: return wind;
  }
  return wind;
}

TableRows parse_table_csv(const std::string& text, const std::string& name, TableKind kind) {
  const std::vector<TableColumn>& spec = table_columns(kind);
  TableRows out;
  out.columns.resize(spec.size());
  std::vector<std::size_t> index(spec.size());
  bool header = false;
  std::size_t width = 0;
  std::istringstream in(text);
  std::string line;
  long number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (!header) {
      for (std::size_t k = 0; k < spec.size(); ++k) {
        std::size_t j = 0;
        while (j < cells.size() && cells[j] != spec[k].name) ++j;
        if (j == cells.size()) fail(name, number, std::string("header: missing column ") + spec[k].name);
        index[k] = j;
      }
      width = cells.size();
      header = true;
      continue;
    }
    if (cells.size() != width)
      fail(name, number, "expected " + std::to_string(width) + " columns, got " + std::to_string(cells.size()));
    for (std::size_t k = 0; k < spec.size(); ++k) {
      const TableColumn& col = spec[k];
      const std::string& c = cells[index[k]];
      const std::string at = std::string("column ") + col.name + ": ";
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || errno == ERANGE) fail(name, number, at + "not a number: '" + c + "'");
      if (!std::isfinite(v)) fail(name, number, at + "must be a finite number, got '" + c + "'");
      if (!((col.min_excluded ? v > col.min : v >= col.min) && v <= col.max))
        fail(name, number, at + range_text(col) + ", got " + c);
      std::vector<double>& x = out.columns[k];
      if (k == 0 && !x.empty() && !(v > x.back()))
        fail(name, number, at + "must increase strictly, got " + c + " after " + number_text(x.back()));
      x.push_back(v);
    }
    out.lines.push_back(number);
  }
  if (!header) throw std::runtime_error(name + ": empty file (header line required)");
  if (out.lines.empty()) throw std::runtime_error(name + ": no rows after the header");
  return out;
}

AtmosphereTable parse_atmosphere_csv(const std::string& text, const std::string& name) {
  const TableRows r = parse_table_csv(text, name, TableKind::Atmosphere);
  AtmosphereTable t;
  std::string error;
  if (!t.fit(r.columns[0], r.columns[1], r.columns[2], &error)) throw std::runtime_error(name + ": " + error);
  return t;
}

AeroTable parse_aero_csv(const std::string& text, const std::string& name) {
  const TableRows r = parse_table_csv(text, name, TableKind::Aerodynamics);
  AeroTable t;
  std::string error;
  if (!t.fit(r.columns[0], r.columns[1], r.columns[2], &error)) throw std::runtime_error(name + ": " + error);
  return t;
}

AtmosphereTable load_atmosphere_csv(const std::string& path) {
  return parse_atmosphere_csv(input_file::read(path, input_file::Kind::Table), path);
}

AeroTable load_aero_csv(const std::string& path) { return parse_aero_csv(input_file::read(path, input_file::Kind::Table), path); }

TableRows load_wind_csv(const std::string& path) {
  return parse_table_csv(input_file::read(path, input_file::Kind::Table), path, TableKind::Wind);
}

}  // namespace gnc::models
