// sin and cos of one angle in one call, for the guidance model's hot path.
// double: the argument reduced by the nearest multiple n of pi/2 (Cody-Waite, pi/2 in two parts
// of 33 + 53 bits), y = x - n pi/2, |y| <= pi/4, then the minimax polynomials of fdlibm's
// __kernel_sin / __kernel_cos (public-domain coefficients, Sun Microsystems 1993) and the quadrant
// of n. Within 1 ulp of glibc's sin/cos on |x| < 7 (tests/flight/models), computed with + - * only, so
// the host and the LEON2 guest give bit-identical results and the guest needs no libm call
// (newlib's sin and cos are the largest cost of a right-hand side there, docs/performance.md).
// Outside |x| <= 1e5 (never for the model's angles) and for NaN/inf: std::sin/std::cos.
// Other scalars (AD types): their sin and cos found by argument-dependent lookup.
#pragma once

#include <cmath>

namespace gnc::models {

template <class S>
void sin_cos(const S& x, S& s, S& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

inline void sin_cos(double x, double& s, double& c) {
  if (!(std::fabs(x) <= 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kInvPio2 = 6.36619772367581382433e-01;  // 2/pi
  constexpr double kPio2Hi = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;   // pi/2 - kPio2Hi
  constexpr double kRound = 6755399441055744.0;            // 1.5 * 2^52: round to nearest integer
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double fn = (x * kInvPio2 + kRound) - kRound;  // needs -ffp-contract=off, no fast-math
  const int n = static_cast<int>(fn);
  const double y = (x - fn * kPio2Hi) - fn * kPio2Lo;
  const double z = y * y;
  const double sy = y + y * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const double cy = 1.0 - (0.5 * z - z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
  switch (n & 3) {
    case 0: s = sy; c = cy; break;
    case 1: s = cy; c = -sy; break;
    case 2: s = -sy; c = -cy; break;
    default: s = -cy; c = sy; break;
  }
}

}  // namespace gnc::models
