// The oracle's optimal-control problem (docs/montecarlo.md, "Oracle"), in the problem concept of
// gnc/sensitivity/problem.hpp: the bank profile that brings one dispersed case closest to the
// target at the stop energy, knowing its world exactly (world.hpp).
//   x = (h, lambda, phi, v, gamma, chi, sigma, sigma_dot), u = sigma_ddot, free duration t_d
//   x' = t_d f: (h .. chi)' by the simulation's truth EOM (models::time_rates: rotating planet,
//        J2, the case's perturbed atmosphere and aerodynamics and mass, wind by (2.3)),
//        sigma' = sigma_dot, sigma_dot' = u
//   psi_s: x(0)[0..5] = the perturbed entry state, sigma(0) = the attitude loop's initial bank,
//          sigma_dot(0) = 0 (the loop starts at rest)
//   psi_f: (E(h_f, v_f) - E_stop) / kEnergyScale = 0, E by (2.20) with the ground-relative speed
//          (what the run stops on)
//   min  (d_f / miss_scale)^2 + w_v ((v_f - v_target) / velocity_scale)^2
//        + w_a int (sigma_ddot / a_max)^2 dt / duration_scale
//        d_f = r_M |e(lambda_f, phi_f) - e(aim)|, the chord between the terminal point and the aim
//        point (p) on the sphere r_M of guidance::miss_distance (equal to the great-circle distance
//        to O(d^3 / r_M^2)); the two small terms only choose among bank profiles of equal miss
//   c <= 0 at every grid point (Table 6.2 and the parachute limit, each with a margin):
//        heat flux (2.26), dynamic pressure (2.27) with the truth density and the air speed,
//        load factor (2.28); the parachute dynamic pressure q / q_max - 1 - (E - E_stop) / relax,
//        which is the limit at the stop energy and is relaxed above it (binding only at the end);
//        (sigma_dot / rate_max)^2 - 1, a bank rate the attitude loop follows with a lead below
//        its 10 deg short-way window (command.hpp)
// p = (lambda_aim, phi_aim): the aim point, the target moved by the flown error (oracle.hpp).
#pragma once

#include <cmath>

#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/path_constraints.hpp"
#include "gnc/ocp/models_scalar.hpp"
#include "gnc/oracle/world.hpp"

namespace gnc::oracle {

enum OracleState : int { kXH = 0, kXLon, kXLat, kXV, kXGamma, kXChi, kXSigma, kXSigmaRate, kNumStates };
enum OraclePath : int { kHeatFlux = 0, kDynamicPressure, kLoadFactor, kChute, kBankRate, kNumPath };
enum OracleParam : int { kAimLon = 0, kAimLat, kNumParams };

struct OracleWeights {
  double miss_scale_m = 10e3;
  double velocity = 1e-4;
  double velocity_scale_mps = 20.0;
  double bank_accel = 1e-4;
  double duration_scale_s = 250.0;
  double chute_relaxation_jkg = 1e4;  // relax of the parachute constraint above the stop energy
  double limit_margin = 0.02;         // the path and parachute limits are planned 2 % inside
};

// Limits of the bank motion the plan may ask for, as fractions of the attitude loop's own:
// rate 0.5 (7.5 deg/s of 15), acceleration 0.6 (3 deg/s^2 of 5).
constexpr double kRateFraction = 0.5;
constexpr double kAccelFraction = 0.6;
constexpr double kEnergyScale = 1e4;  // [J/kg]

class OracleProblem {
 public:
  static constexpr int nx = kNumStates, nu = 1, np = kNumParams, nc = kNumPath, n_initial = 8, n_final = 1;
  static constexpr bool free_duration = true;

  OracleProblem(const World& world, const OracleWeights& weights)
      : w_(world), k_(weights), rate_max_(kRateFraction * world.attitude.max_rate),
        accel_max_(kAccelFraction * world.attitude.max_accel) {}

  const World& world() const { return w_; }
  const OracleWeights& weights() const { return k_; }
  double rate_max() const { return rate_max_; }    // [rad/s]
  double accel_max() const { return accel_max_; }  // [rad/s^2]

  template <class T>
  void dynamics(const T* x, const T* u, const T*, T* f) const {
    const models::StateVector<T> s = state(x);
    const models::StateVector<T> r = models::time_rates(w_.model, s, x[kXSigma], w_.wind.at(x[kXH]));  // (2.15, 2.17)
    for (int j = 0; j < 6; ++j) f[j] = r[j];
    f[kXSigma] = x[kXSigmaRate];
    f[kXSigmaRate] = u[0];
  }

  template <class T>
  T lagrange(const T*, const T* u, const T*) const {
    const T a = u[0] / accel_max_;
    return a * a * (k_.bank_accel / k_.duration_scale_s);
  }

  template <class T>
  T mayer(const T* xf, const T&, const T* p) const {
    using std::cos;
    using std::sin;
    // |e_f - e_aim|^2 = 2 - 2 cos(central angle)
    const T c = sin(xf[kXLat]) * sin(p[kAimLat]) + cos(xf[kXLat]) * cos(p[kAimLat]) * cos(xf[kXLon] - p[kAimLon]);
    const double r = models::kMarsRadius / k_.miss_scale_m;
    const T dv = (xf[kXV] - w_.target_velocity_mps) / k_.velocity_scale_mps;
    return (2.0 - 2.0 * c) * (r * r) + dv * dv * k_.velocity;
  }

  template <class T>
  void initial(const T* x0, const T*, T* psi) const {
    for (int j = 0; j < 6; ++j) psi[j] = x0[j] - w_.entry[j];
    psi[6] = x0[kXSigma] - w_.initial_bank_rad;
    psi[7] = x0[kXSigmaRate];
  }

  template <class T>
  void final(const T* xf, const T*, T* psi) const {
    psi[0] = (energy(xf) - w_.stop_energy_jkg) / kEnergyScale;
  }

  template <class T>
  void path(const T* x, const T*, const T*, T* c) const {
    const models::StateVector<T> s = state(x);
    const models::AeroState<T> a = models::aero_state(w_.model, s, w_.wind.at(x[kXH]));
    const double keep = 1.0 - k_.limit_margin;
    const entry::PathLimits& lim = w_.limits;
    const T q = models::dynamic_pressure(a.rho, a.v_air_norm);  // (2.27)
    c[kHeatFlux] = models::heat_flux(a.rho, a.v_air_norm, w_.model.vehicle.nose_radius) / (keep * lim.heat_flux) - 1.0;
    c[kDynamicPressure] = q / (keep * lim.dynamic_pressure) - 1.0;
    c[kLoadFactor] = models::load_factor(a.drag, a.lift) / (keep * lim.load_factor) - 1.0;  // (2.28)
    c[kChute] = q / (keep * w_.chute_limit_pa) - 1.0 - (energy(x) - w_.stop_energy_jkg) / k_.chute_relaxation_jkg;
    const T r = x[kXSigmaRate] / rate_max_;
    c[kBankRate] = r * r - 1.0;
  }

  template <class T>
  T duration(const T*) const { return T(0.0); }  // free duration: unused

 private:
  template <class T>
  static models::StateVector<T> state(const T* x) {
    models::StateVector<T> s;
    s << x[kXH], x[kXLon], x[kXLat], x[kXV], x[kXGamma], x[kXChi];
    return s;
  }
  template <class T>
  static T energy(const T* x) {
    return models::specific_energy(models::Planet{}, x[kXH], x[kXV]);  // (2.20), as scenario::stop_energy_jkg
  }

  World w_;
  OracleWeights k_;
  double rate_max_, accel_max_;
};

}  // namespace gnc::oracle

namespace gnc::ocp {
// Fixed-size duals over the problem's step variables (x, u_i, u_i+1, t_d, p): 13 of them.
template <>
struct DualsFor<oracle::OracleProblem> {
  static constexpr int N = oracle::OracleProblem::nx + 2 * oracle::OracleProblem::nu + 1 + oracle::OracleProblem::np;
  using First = ad::Dual<false, N>;
  using Second = ad::Dual<true, N>;
};
}  // namespace gnc::ocp
