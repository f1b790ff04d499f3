// AeroTable fit and the representative 70-degree sphere-cone table (docs/models.md).
#include "gnc/models/aerodynamics.hpp"

namespace gnc::models {

bool AeroTable::fit(const std::vector<double>& mach, const std::vector<double>& cd,
                    const std::vector<double>& cl, std::string* error) {
  const std::size_t n = mach.size();
  if (cd.size() != n || cl.size() != n) {
    if (error) *error = "aero: columns differ in length";
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(cd[i] > 0.0)) {
      if (error) *error = "aero: cd must be > 0 at row " + std::to_string(i);
      return false;
    }
  }
  std::string e;
  if (!cd_.fit(mach, cd, Extrapolation::Clamp, &e) || !cl_.fit(mach, cl, Extrapolation::Clamp, &e)) {
    if (error) *error = "aero: " + e;
    cd_ = CubicSpline();
    cl_ = CubicSpline();
    return false;
  }
  return true;
}

AeroTable AeroTable::representative() {
  // Placeholder shape, calibrated in docs/models.md.
  static const std::vector<double> mach = {0.5, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0};
  static const std::vector<double> cd = {1.05, 1.15, 1.30, 1.42, 1.50, 1.55, 1.60, 1.63, 1.65, 1.66, 1.66};
  static const std::vector<double> cl = {0.16, 0.20, 0.24, 0.28, 0.30, 0.31, 0.32, 0.326, 0.33, 0.332, 0.332};
  AeroTable t;
  t.fit(mach, cd, cl);
  return t;
}

}  // namespace gnc::models
