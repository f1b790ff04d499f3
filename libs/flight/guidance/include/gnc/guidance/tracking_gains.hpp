// Energy-domain PID gains of the drag-error feedback (3.33),
//   nu = -K_P dD - K_D dD' - K_I J,   J = integral of dD dE from the reset energy to E,
// placed from a natural frequency omega, a damping ratio zeta and a real integral pole
// p = ratio * omega, all per unit of *flight energy* s = E_reset - E (s grows along the flight,
// dE < 0). The closed loop (3.36) with the integral state has, in s, the characteristic
// polynomial (mu + p)(mu^2 + 2 zeta omega mu + omega^2), which requires
//   K_P = omega^2 + 2 zeta omega p,  K_D = -(2 zeta omega + p),  K_I = -p omega^2.
// K_D and K_I are negative because energy decreases: with the positive gains of (3.36) read
// literally the error would decay towards *higher* energy, i.e. grow in flight; the time-domain
// gains (3.40) K_P,t = K_P E-dot^2 and K_D,t = K_D E-dot - E-ddot/E-dot are then positive.
#pragma once

namespace gnc::guidance {

struct TrackingGains {
  double kp = 0.0;  // [1/(J/kg)^2]
  double kd = 0.0;  // [1/(J/kg)]
  double ki = 0.0;  // [1/(J/kg)^3]
};

TrackingGains tracking_gains(double omega_per_jkg, double damping, double integral_pole_ratio);

}  // namespace gnc::guidance
