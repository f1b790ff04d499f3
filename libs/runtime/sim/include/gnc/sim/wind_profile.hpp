// Horizontal wind against altitude (north, east components relative to the ground): linearly
// interpolated in a table and held beyond its ends (a constant wind is a one-row table), or the
// sinusoid of the Monte Carlo campaign (thesis Section 6.5.1, Figure 6.15).
#pragma once

#include <string>
#include <vector>

#include "gnc/models/state.hpp"

namespace gnc::sim {

// Speed a(h) sin(2 pi h / wavelength + phase) along direction (where the air moves to, from
// north), a(h) linear from amplitude_chute at altitude_chute to amplitude_entry at altitude_entry.
struct WindSineProfile {
  double amplitude_entry_mps = 0.0;
  double amplitude_chute_mps = 0.0;
  double altitude_entry_m = 120e3;
  double altitude_chute_m = 10e3;
  double wavelength_m = 20e3;  // > 0
  double phase_rad = 0.0;
  double direction_rad = 0.0;
};

struct WindPoint {
  double altitude_m;
  double north_mps;
  double east_mps;
};

class WindProfile {
 public:
  WindProfile() = default;  // calm
  explicit WindProfile(std::vector<WindPoint> table);  // altitudes strictly increasing
  static WindProfile constant(double north_mps, double east_mps);
  static WindProfile sine(const WindSineProfile& p);
  // CSV with a header naming altitude_m, north_mps, east_mps; errors name file and line.
  static WindProfile load_csv(const std::string& path);
  // The same for a file's text already in memory; `name` stands for the file in every message.
  static WindProfile parse_csv(const std::string& text, const std::string& name);

  bool calm() const { return table_.empty() && !sine_; }
  // Wind velocity in NED (no vertical component).
  models::Vector3<double> at(double altitude_m) const;

 private:
  models::Vector3<double> table_at(double altitude_m) const;

  std::vector<WindPoint> table_;
  bool sine_ = false;
  WindSineProfile sine_profile_;
};

}  // namespace gnc::sim
