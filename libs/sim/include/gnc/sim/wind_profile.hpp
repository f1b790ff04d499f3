// Horizontal wind against altitude (north, east components relative to the ground), linearly
// interpolated in a table and held beyond its ends; a constant wind is a one-row table.
#pragma once

#include <string>
#include <vector>

#include "gnc/models/state.hpp"

namespace gnc::sim {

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
  // CSV with a header naming altitude_m, north_mps, east_mps; errors name file and line.
  static WindProfile load_csv(const std::string& path);

  bool calm() const { return table_.empty(); }
  // Wind velocity in NED (no vertical component).
  models::Vector3<double> at(double altitude_m) const;

 private:
  std::vector<WindPoint> table_;
};

}  // namespace gnc::sim
