// Horizontal wind against altitude (north, east components relative to the ground): linearly
// interpolated in a table and held beyond its ends (a constant wind is a one-row table), or the
// sinusoid of the Monte Carlo campaign (thesis Section 6.5.1, Figure 6.15).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "gnc/models/constants.hpp"
#include "gnc/models/scalar.hpp"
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
  // Wind velocity in NED (no vertical component), templated on the altitude's scalar so that an
  // optimal-control problem can differentiate it (the oracle, docs/montecarlo.md); the same
  // arithmetic for every scalar, so the doubles are those of the simulation.
  template <class S>
  models::Vector3<S> at(const S& altitude_m) const;

 private:
  template <class S>
  models::Vector3<S> table_at(const S& altitude_m) const;

  std::vector<WindPoint> table_;
  bool sine_ = false;
  WindSineProfile sine_profile_;
};

template <class S>
models::Vector3<S> WindProfile::at(const S& h) const {
  using std::cos;
  using std::sin;
  if (!sine_) return table_at(h);
  const WindSineProfile& p = sine_profile_;
  // Amplitude linear in altitude between the two anchors, held outside (models::altitude_taper).
  const double hv = models::value_of(h);
  const double t_low = (hv - p.altitude_chute_m) / (p.altitude_entry_m - p.altitude_chute_m);
  const double span = p.amplitude_entry_mps - p.amplitude_chute_mps;
  S a = S(p.amplitude_entry_mps);
  if (p.altitude_entry_m != p.altitude_chute_m) {
    if (t_low > 0.0 && t_low < 1.0)
      a = p.amplitude_chute_mps + (h - p.altitude_chute_m) / (p.altitude_entry_m - p.altitude_chute_m) * span;
    else
      a = S(p.amplitude_chute_mps + (t_low <= 0.0 ? 0.0 : 1.0) * span);
  }
  const S speed = a * sin(2.0 * models::kPi * h / p.wavelength_m + p.phase_rad);
  models::Vector3<S> w;
  w << speed * std::cos(p.direction_rad), speed * std::sin(p.direction_rad), S(0.0);
  return w;
}

template <class S>
models::Vector3<S> WindProfile::table_at(const S& h) const {
  models::Vector3<S> w;
  w << S(0.0), S(0.0), S(0.0);
  if (table_.empty()) return w;
  const double hv = models::value_of(h);
  if (!(hv > table_.front().altitude_m)) {  // below the table, or NaN: the first row
    w << S(table_.front().north_mps), S(table_.front().east_mps), S(0.0);
    return w;
  }
  if (hv >= table_.back().altitude_m) {
    w << S(table_.back().north_mps), S(table_.back().east_mps), S(0.0);
    return w;
  }
  std::size_t i = 1;
  while (table_[i].altitude_m < hv) ++i;
  const WindPoint& a = table_[i - 1];
  const WindPoint& b = table_[i];
  const S t = (h - a.altitude_m) / (b.altitude_m - a.altitude_m);
  w << a.north_mps + t * (b.north_mps - a.north_mps), a.east_mps + t * (b.east_mps - a.east_mps), S(0.0);
  return w;
}

}  // namespace gnc::sim
