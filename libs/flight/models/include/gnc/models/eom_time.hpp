// Time-domain equations of motion over the rotating planet (Section 2.5.1, 2.7), templated on
// the scalar S. The ground-relative velocity in NED is v (cos g cos chi, cos g sin chi, -sin g)
// (the thesis's (2.10) prints +v sin g in the down component; with h-dot = v sin g (2.15a) the
// down component is -v sin g). Kinematics (2.15); dynamics from Newton's law in the inertial
// frame projected on the trajectory-axis frame (e_v along v; e_n perpendicular to v in the
// vertical plane, pointing up; e_b = e_v x e_n, horizontal, to the right):
//   v-dot       = a.e_v + W^2 r cos(phi)(sin g cos(phi) - cos g sin(phi) cos chi)
//   v g-dot     = a.e_n + (v^2/r) cos g + 2 W v cos(phi) sin chi
//                       + W^2 r cos(phi)(cos g cos(phi) + sin g sin(phi) cos chi)
//   v cos g chi-dot = a.e_b + (v^2/r) cos^2 g sin chi tan(phi) - 2 W v (sin g cos(phi) cos chi
//                       - cos g sin(phi)) + W^2 r sin(phi) cos(phi) sin chi
// where a is the specific force of gravity (central + J2, radial and north components) and the
// aerodynamic acceleration. With central gravity and no wind this is (2.17); note (2.17b) as
// printed has a minus sign in its last bracket, the plus above is the correct centrifugal term
// (verified against a Cartesian inertial computation in tests/flight/models).
//
// Aerodynamics with wind w (NED, relative to the ground): air velocity v_a = v_gnd - w (2.3);
// drag -D e_a along the air velocity, lift L e_l perpendicular to it, e_l = cos(sigma) e_l0 +
// sin(sigma) (e_a x e_l0), where e_l0 is the unit "up" direction perpendicular to e_a (bank 0 =
// lift up in the vertical plane holding v_a). D, L from (2.2) with the air speed and Mach
// |v_a|/c(h) (2.6). Undefined for a vertical air velocity.
#pragma once

#include <cmath>

#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/entry_model.hpp"
#include "gnc/models/gravity.hpp"
#include "gnc/models/state.hpp"

namespace gnc::models {

// Ground-relative velocity in NED (2.10, with the down sign as above).
template <class S>
Vector3<S> ground_velocity_ned(const StateVector<S>& x) {
  using std::cos;
  using std::sin;
  const S v = x[kV], g = x[kGamma], chi = x[kChi];
  Vector3<S> out;
  out << v * cos(g) * cos(chi), v * cos(g) * sin(chi), -v * sin(g);
  return out;
}

// Aerodynamic acceleration vector in NED from the air velocity, D, L and bank angle.
template <class S>
Vector3<S> aero_acceleration_ned(const Vector3<S>& v_air, const S& drag, const S& lift,
                                 const S& sigma) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S va = sqrt(dot3(v_air, v_air));
  const Vector3<S> ea = v_air / va;
  // e_l0 = (u - (u.e_a) e_a) / |...| with u = (0, 0, -1) (up), written out with double constants.
  Vector3<S> p;
  p << ea[2] * ea[0], ea[2] * ea[1], ea[2] * ea[2] - 1.0;
  const S pn = sqrt(dot3(p, p));
  const Vector3<S> el0 = p / pn;
  const S cs = cos(sigma), ss = sin(sigma);
  const Vector3<S> el = cs * el0 + ss * cross3(ea, el0);
  return -drag * ea + lift * el;
}

// Sines and cosines of the state's flight-path angle, heading and latitude.
template <class S>
struct StateTrig {
  S sg, cg;  // sin, cos of gamma
  S sc, cc;  // sin, cos of chi
  S sp, cp;  // sin, cos of phi
};

// State rates (2.15, 2.17) over the rotating planet from the specific force (gravity and
// aerodynamics) projected on the trajectory axes: a_v on e_v, a_n on e_n, a_b on e_b [m/s^2];
// r = r_M + h (2.8). The one form of the rotating equations: the simulation (time_rates_from_aero)
// and the rotating guidance model (eom_guidance.hpp) both end here.
template <class S>
StateVector<S> rates_from_trajectory_force(const Planet& planet, const StateVector<S>& x, const S& r,
                                           const StateTrig<S>& t, const S& a_v, const S& a_n, const S& a_b) {
  const S v = x[kV];
  const S &sg = t.sg, &cg = t.cg, &sc = t.sc, &cc = t.cc, &sp = t.sp, &cp = t.cp;
  const double w = planet.rate();
  StateVector<S> dx;
  dx[kH] = v * sg;                    // (2.15a)
  dx[kLon] = v * cg * sc / (r * cp);  // (2.15b)
  dx[kLat] = v * cg * cc / r;         // (2.15c)
  // (2.17a-c), generalised to any specific force a
  dx[kV] = a_v + w * w * r * cp * (sg * cp - cg * sp * cc);
  dx[kGamma] = (a_n + v * v / r * cg + 2.0 * w * v * cp * sc +
                w * w * r * cp * (cg * cp + sg * sp * cc)) / v;
  dx[kChi] = (a_b + v * v / r * cg * cg * sc * sp / cp - 2.0 * w * v * (sg * cp * cc - cg * sp) +
              w * w * r * sp * cp * sc) / (v * cg);
  return dx;
}

// State rates given the aerodynamic acceleration vector (NED) at state x.
template <class S>
StateVector<S> time_rates_from_aero(const Planet& planet, const StateVector<S>& x,
                                    const Vector3<S>& aero_ned) {
  using std::cos;
  using std::sin;
  const S r = planet.radius + x[kH];  // (2.8)
  const S phi = x[kLat], g = x[kGamma], chi = x[kChi];
  const StateTrig<S> t{sin(g), cos(g), sin(chi), cos(chi), sin(phi), cos(phi)};
  const Gravity<S> grav = gravity(planet, r, t.sp, t.cp);
  Vector3<S> a;  // specific force: gravity (north, 0, down) + aerodynamics
  a << grav.north + aero_ned[0], aero_ned[1], grav.down + aero_ned[2];
  const S a_v = a[0] * t.cg * t.cc + a[1] * t.cg * t.sc - a[2] * t.sg;
  const S a_n = -a[0] * t.sg * t.cc - a[1] * t.sg * t.sc - a[2] * t.cg;
  const S a_b = -a[0] * t.sc + a[1] * t.cc;
  return rates_from_trajectory_force(planet, x, r, t, a_v, a_n, a_b);
}

// Aerodynamic quantities at a state: air velocity, air speed, Mach, density, D, L.
template <class S>
struct AeroState {
  Vector3<S> v_air;  // NED
  S v_air_norm;
  S mach;
  S rho;
  S cd, cl;
  S drag, lift;
};

template <class S, class Atmo, class Aero>
AeroState<S> aero_state(const EntryModel<Atmo, Aero>& m, const StateVector<S>& x,
                        const Vector3<S>& wind_ned) {
  using std::sqrt;
  AeroState<S> s;
  s.v_air = ground_velocity_ned(x) - wind_ned;  // (2.3)
  s.v_air_norm = sqrt(dot3(s.v_air, s.v_air));
  const auto atm = m.atmosphere.eval(x[kH]);
  s.rho = atm.rho;
  s.mach = s.v_air_norm / atm.c;  // (2.6)
  const auto co = m.aero.eval(s.mach);
  s.cd = co.cd;
  s.cl = co.cl;
  const AeroAccelerations<S> da =
      aero_accelerations(s.rho, s.v_air_norm, s.cd, s.cl, m.vehicle.mass, m.vehicle.area);  // (2.2)
  s.drag = da.drag;
  s.lift = da.lift;
  return s;
}

// Full time-domain rates with atmosphere, aerodynamics, bank angle sigma and wind (NED).
template <class S, class Atmo, class Aero>
StateVector<S> time_rates(const EntryModel<Atmo, Aero>& m, const StateVector<S>& x,
                          const S& sigma, const Vector3<S>& wind_ned) {
  const AeroState<S> s = aero_state(m, x, wind_ned);
  return time_rates_from_aero(m.planet, x, aero_acceleration_ned(s.v_air, s.drag, s.lift, sigma));
}

// Without wind.
template <class S, class Atmo, class Aero>
StateVector<S> time_rates(const EntryModel<Atmo, Aero>& m, const StateVector<S>& x,
                          const S& sigma) {
  return time_rates(m, x, sigma, Vector3<S>(Vector3<S>::Zero()));
}

}  // namespace gnc::models
