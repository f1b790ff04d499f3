#include "gnc/guidance/drag_law.hpp"

#include <cmath>

namespace gnc::guidance {

DragLawTerms drag_law_terms(const DragModelPoint& m, const DragLawInput& in) {
  const double D = in.drag;
  const double h = in.altitude;
  const double v = in.velocity;
  const double sg = std::sin(in.flight_path);
  const double cg = std::cos(in.flight_path);
  const double r = in.radius + h;            // (2.8)
  const double g = in.mu / (r * r);          // (2.7)
  const double g_h = -2.0 * in.mu / (r * r * r);

  // Mach M = v/c(h) (2.6) and its partials.
  const double M_h = -v * m.c_h / (m.c * m.c);
  const double M_v = 1.0 / m.c;
  const double M_hh = -v * (m.c_hh / (m.c * m.c) - 2.0 * m.c_h * m.c_h / (m.c * m.c * m.c));
  const double M_hv = -m.c_h / (m.c * m.c);
  // Logarithmic partials of density and drag coefficient.
  const double l_h = m.rho_h / m.rho;
  const double l_hh = m.rho_hh / m.rho - l_h * l_h;
  const double k = m.cd_m / m.cd;
  const double k_M = m.cd_mm / m.cd - k * k;
  // Partials of ln D (3.21).
  const double f_h = l_h + k * M_h;
  const double f_v = 2.0 / v + k * M_v;
  const double f_hh = l_hh + k_M * M_h * M_h + k * M_hh;
  const double f_hv = k_M * M_h * M_v + k * M_hv;
  const double f_vv = -2.0 / (v * v) + k_M * M_v * M_v;

  // First energy derivatives of the state.
  const double h1 = -sg / D;                            // (2.23a)
  const double v1 = (D + g * sg) / (D * v);             // (2.25b)
  const double gam1_0 = -(1.0 / r - g / (v * v)) * cg / D;  // (2.25c) at u = 0
  const double gam1_u = -1.0 / (v * v);                 // (2.25c), coefficient of u

  const double q = f_h * h1 + f_v * v1;
  const double D1 = D * q;  // (3.25b)

  // Second energy derivatives, split into the part at u = 0 and the coefficient of u.
  const double h2_0 = sg * D1 / (D * D) - cg * gam1_0 / D;  // (3.28)
  const double h2_u = -cg * gam1_u / D;
  const double v2_0 = -(g_h * h1 * h1 + g * h2_0) / v - v1 * v1 / v;  // (3.29) with dg/dh
  const double v2_u = -g * h2_u / v;

  const double q1_0 = f_hh * h1 * h1 + 2.0 * f_hv * h1 * v1 + f_vv * v1 * v1 + f_h * h2_0 + f_v * v2_0;
  const double q1_u = f_h * h2_u + f_v * v2_u;

  DragLawTerms t;
  t.drag_d1 = D1;
  t.a = D * (q * q + q1_0);  // (3.25c), (3.30)
  t.b = D * q1_u;            // (3.30)
  return t;
}

}  // namespace gnc::guidance
