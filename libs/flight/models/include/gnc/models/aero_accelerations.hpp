// Drag and lift accelerations D = F_D/m, L = F_L/m from (2.1, 2.2).
#pragma once

namespace gnc::models {

template <class S>
struct AeroAccelerations {
  S drag;  // D [m/s^2]
  S lift;  // L [m/s^2]
};

// q = rho v^2 / 2 (2.1); D = q S CD / m (2.2a); L = q S CL / m (2.2b).
template <class S>
AeroAccelerations<S> aero_accelerations(const S& rho, const S& v_air, const S& cd, const S& cl,
                                        double mass, double area) {
  const S qs = 0.5 * rho * v_air * v_air * (area / mass);
  return {qs * cd, qs * cl};
}

}  // namespace gnc::models
