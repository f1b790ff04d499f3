// The rocket-car catalog shared by the Theta tests (built once per process).
#pragma once

#include <cstdint>
#include <random>

#include "gnc/feedback_analysis/rocket_car_catalog.hpp"

namespace gnc::feedback_law::test {

inline const Catalog& rocket_car() {
  static const Catalog c = feedback_analysis::rocket_car_catalog();
  return c;
}

// Uniform in [-1, 1[ from the raw 64-bit stream (portable, unlike std distributions).
inline double uniform_pm1(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

}  // namespace gnc::feedback_law::test
