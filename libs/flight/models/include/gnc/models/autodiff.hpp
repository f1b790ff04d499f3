// Eigen::AutoDiffScalar support for the templated models (value_of, nested AD included).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "gnc/models/scalar.hpp"

namespace gnc::models {

template <class D>
struct ValueOf<Eigen::AutoDiffScalar<D>> {
  static double get(const Eigen::AutoDiffScalar<D>& x) { return value_of(x.value()); }
};

}  // namespace gnc::models
