// Scalar-type support for the templated models: value_of(S) extracts the double value of a
// scalar (to locate spline intervals and take branches without breaking AD), and the math
// functions are called unqualified after `using std::sin;` etc. so that ADL finds the
// overloads of AD types (Eigen::AutoDiffScalar in namespace Eigen, ADOL-C adouble globally).
//
// To support a new scalar type, specialise gnc::models::ValueOf<T> before the first use, e.g.
//   template <> struct gnc::models::ValueOf<adouble> {
//     static double get(const adouble& x) { return x.getValue(); } };
// (Eigen::AutoDiffScalar is supported by gnc/models/autodiff.hpp.)
#pragma once

#include <type_traits>

namespace gnc::models {

template <class S, class Enable = void>
struct ValueOf;

template <class S>
struct ValueOf<S, std::enable_if_t<std::is_arithmetic_v<S>>> {
  static double get(const S& x) { return static_cast<double>(x); }
};

template <class S>
inline double value_of(const S& x) {
  return ValueOf<S>::get(x);
}

}  // namespace gnc::models
