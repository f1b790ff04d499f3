// Translational state x = (h, lambda, phi, v, gamma, chi) (2.9, Table 2.3): altitude [m],
// longitude [rad], geocentric latitude [rad], ground-relative speed [m/s], flight-path angle
// [rad, positive up], heading [rad, from north towards east].
#pragma once

#include <Eigen/Core>

namespace gnc::models {

template <class S>
using StateVector = Eigen::Matrix<S, 6, 1>;
template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;

enum StateIndex : int { kH = 0, kLon = 1, kLat = 2, kV = 3, kGamma = 4, kChi = 5 };

// Dot and cross products written out in S (Eigen's versions call conj(), which some AD types,
// e.g. ADOL-C's adouble, do not support).
template <class S>
S dot3(const Vector3<S>& a, const Vector3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class S>
Vector3<S> cross3(const Vector3<S>& a, const Vector3<S>& b) {
  Vector3<S> c;
  c << a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0];
  return c;
}

}  // namespace gnc::models
