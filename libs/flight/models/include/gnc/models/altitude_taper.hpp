// The amplitude of the atmosphere's sinusoidal perturbations (thesis Section 6.5.1: largest at
// the entry altitude, reduced at parachute opening): linear in altitude between two anchors,
// held constant outside them.
#pragma once

namespace gnc::models {

// a_low at h_low, a_high at h_high (a_high when the two altitudes coincide).
inline double altitude_taper(double h, double h_low, double a_low, double h_high, double a_high) {
  if (h_high == h_low) return a_high;
  double t = (h - h_low) / (h_high - h_low);
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return a_low + t * (a_high - a_low);
}

}  // namespace gnc::models
