// Makes the AD scalars of gnc/ocp/dual.hpp usable with the scalar-templated libs/flight/models code
// (gnc::models::value_of for spline intervals and branches).
#pragma once

#include "gnc/models/scalar.hpp"
#include "gnc/ocp/dual.hpp"

namespace gnc::models {

template <bool S, int N>
struct ValueOf<ocp::ad::Dual<S, N>> {
  static double get(const ocp::ad::Dual<S, N>& x) { return x.v; }
};

}  // namespace gnc::models
