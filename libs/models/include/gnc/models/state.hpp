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

}  // namespace gnc::models
