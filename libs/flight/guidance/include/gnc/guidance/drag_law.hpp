// The energy-domain drag dynamics of the guidance model and their feedback-linearised form
// D'' = a + b u (3.30), u = (L/D) cos(sigma) the vertical lift-over-drag (3.23).
//
// Guidance model: non-rotating spherical planet, central gravity g = mu/r^2 (2.7), state
// (h, v, gamma) with energy E as the independent variable, (.)' = d(.)/dE:
//   h' = -sin(gamma)/D                                   (2.23a)
//   v' = (D + g sin(gamma)) / (D v)                       (2.25b)
//   gamma' = -u/v^2 - (1/r - g/v^2) cos(gamma)/D          (2.25c)
// and the output D = k rho(h) v^2 C_D(M) S/(2m) (3.21), M = v/c(h), k a constant model scale.
//
// With ln D = ln k + ln rho(h) + 2 ln v + ln C_D(M) + const the terms are written through the
// partial derivatives f_h = d lnD/dh, f_v = d lnD/dv and their second partials:
//   D'  = D q,  q = f_h h' + f_v v'                                             (3.25b)
//   D'' = D (q^2 + q'),  q' = f_hh h'^2 + 2 f_hv h' v' + f_vv v'^2 + f_h h'' + f_v v''  (3.25c)
//   h'' = sin(gamma) D'/D^2 - cos(gamma) gamma'/D                               (3.28)
//   v'' = -(dg/dh h'^2 + g h'')/v - v'^2/v                                      ((3.29) + dg/dh)
// gamma' is affine in u, hence so are h'', v'', q' and D'': a = D'' at u = 0 and
// b = D (f_h - g f_v/v) cos(gamma)/v^2 (docs/drag_tracking.md, "a and b").
// Unlike (3.25) (constant g), the dg/dh term of v'' is kept: the result is the exact second
// derivative of the guidance model, which tests/flight/guidance checks against finite differences.
#pragma once

namespace gnc::guidance {

// Model quantities at the current altitude and Mach number (unscaled; only their
// logarithmic derivatives enter the law, the drag level enters through DragLawInput::drag).
struct DragModelPoint {
  double rho = 0.0, rho_h = 0.0, rho_hh = 0.0;  // density [kg/m^3] and d/dh, d2/dh2
  double c = 0.0, c_h = 0.0, c_hh = 0.0;        // speed of sound [m/s] and d/dh, d2/dh2
  double cd = 0.0, cd_m = 0.0, cd_mm = 0.0;     // C_D(M) and d/dM, d2/dM2
};

struct DragLawInput {
  double drag = 0.0;       // D of the guidance model at the state [m/s^2]
  double altitude = 0.0;   // h [m]
  double velocity = 0.0;   // v [m/s]
  double flight_path = 0.0;  // gamma [rad]
  double mu = 0.0;         // mu_M [m^3/s^2]
  double radius = 0.0;     // r_M [m]
};

struct DragLawTerms {
  double drag_d1 = 0.0;  // D' [(m/s^2)/(J/kg)]
  double a = 0.0;        // D'' at u = 0 [(m/s^2)/(J/kg)^2]
  double b = 0.0;        // dD''/du [(m/s^2)/(J/kg)^2]
};

DragLawTerms drag_law_terms(const DragModelPoint& m, const DragLawInput& in);

}  // namespace gnc::guidance
