// Seeded random numbers that are bit-identical on every platform and standard library:
// std::mt19937_64 is fully specified by the standard, its distributions are not, so the
// transforms are our own (53-bit uniform, Box-Muller normal).
#pragma once

#include <cstdint>
#include <random>

namespace gnc::random {

class RandomSource {
 public:
  explicit RandomSource(uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double normal();
  double normal(double sigma) { return sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// Independent stream seeds derived from one scenario seed (SplitMix64 of seed and stream id),
// so that e.g. IMU and navigation noise do not depend on each other's draw counts.
uint64_t derive_seed(uint64_t seed, uint64_t stream);

}  // namespace gnc::random
