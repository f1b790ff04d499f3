#include "gnc/sim/wind_profile.hpp"

#include "gnc/models/csv_loaders.hpp"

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

namespace {

WindProfile from_rows(const models::TableRows& r) {
  std::vector<WindPoint> rows;
  for (std::size_t i = 0; i < r.lines.size(); ++i) rows.push_back({r.columns[0][i], r.columns[1][i], r.columns[2][i]});
  return WindProfile(std::move(rows));
}

}  // namespace

WindProfile WindProfile::load_csv(const std::string& path) { return from_rows(models::load_wind_csv(path)); }

WindProfile WindProfile::parse_csv(const std::string& text, const std::string& name) {
  return from_rows(models::parse_table_csv(text, name, models::TableKind::Wind));
}

}  // namespace gnc::sim
