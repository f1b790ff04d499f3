// Demo workload for the LEON2 tool chain, compiled both for the host and for LEON2: RK4 steps
// of small ODEs, a 6x6 LU solve with Eigen, libm calls and 64-bit integer/conversion helpers.
// Every result is recorded as its bit pattern so that the two builds can be compared exactly.
#pragma once
#include <cstdint>

namespace leon2demo {

enum class Kind : std::uint8_t {
  Exact,  // IEEE arithmetic or integer: host and LEON2 must agree bit for bit
  Libm    // goes through libm (newlib vs glibc): agree within 1e-12 relative
};

struct Entry {
  const char *name;
  Kind kind;
  bool is_int;          // bits is an int64, not a double
  std::uint64_t bits;
};

struct Results {
  static constexpr int kMax = 64;
  Entry entry[kMax];
  int n = 0;
  void add(const char *name, double v, Kind kind);
  void add_int(const char *name, std::int64_t v);
};

// State of x'' = -omega^2 x - 2 zeta omega x' after `steps` classical RK4 steps of size h.
struct Osc {
  double x, v;
};
Osc rk4_oscillator(Osc s, double omega, double zeta, double h, int steps);

// Pendulum theta'' = -sin(theta) (libm) after `steps` RK4 steps.
Osc rk4_pendulum(Osc s, double h, int steps);

// Everything above with fixed inputs (read through volatiles: nothing is constant-folded).
void run_all(Results &r);

// The measured "call" of the demo: 100 RK4 steps plus a 6x6 LU solve.
double workload();

}  // namespace leon2demo
