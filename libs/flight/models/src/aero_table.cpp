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
  // Representative 70-degree sphere-cone at trim (-12.5 deg): CD rising from subsonic to a
  // hypersonic plateau of 1.655, L/D = CL/CD near 0.2 from Mach 1.5 up (0.14-0.18 below).
  // Shape after public MSL/Phoenix-class data; the level of CD is calibrated together with the
  // atmosphere for the corridor margin (docs/models.md).
  static const std::vector<double> mach = {0.5, 0.8, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0};
  static const std::vector<double> cd = {1.04, 1.14, 1.29, 1.41, 1.49, 1.54, 1.59, 1.62, 1.645, 1.655, 1.655};
  static const std::vector<double> cl = {0.15, 0.19, 0.23, 0.27, 0.30, 0.31, 0.32, 0.325, 0.329, 0.331, 0.331};
  AeroTable t;
  t.fit(mach, cd, cl);
  return t;
}

}  // namespace gnc::models
