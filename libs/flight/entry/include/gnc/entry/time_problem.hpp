// Thesis Problem 6.15: Mars entry in normalised time over a non-rotating planet, in the problem
// concept of gnc/sensitivity/problem.hpp; optionally over the rotating planet, with or without J2
// (the model's planet, planet_model.hpp).
//   x = (h, lambda, phi, v, gamma, chi, sigma) (6.13), u = sigma_dot (6.14), free duration t_d.
//   min  w_V (v_f - v_target)^2 + t_d int_0^1 w_H J_H' + w_L J_L' + w_R J_R' dtau          (6.16a)
//        (normalised integrands, problem_config.hpp)
//   x' = t_d f(x, u, p): translational rates from the libs/flight/models guidance EOM
//        (eom_guidance.hpp: with Planet::guidance() non-rotating, central gravity, no wind:
//        exactly (6.16b); with a rotating planet and/or J2 the rotating (2.17)), sigma' = u
//   psi_s = p(h_s..chi_s) - x(0)[0..5] = 0 (sigma(0) is free, as in the thesis)           (6.16c)
//   psi_f = p(h_f, lambda_f, phi_f) - x(1)[0..2] = 0                                      (6.16d)
//        v_f <= 450 m/s is a bound on the terminal state node (set by gnc_entry_ocp)       (6.16d)
//   c = (q/q_max - 1, d/d_max - 1, n/n_max - 1) <= 0 (6.16e, divided by the limits so that all
//        three are O(1)); q and d with the nominal density, n with the perturbed D and L
//   L, D perturbed by (6.16f, 6.16g) through model_adapters.hpp.
#pragma once

#include <cmath>

#include "gnc/entry/model_adapters.hpp"
#include "gnc/entry/parameters.hpp"
#include "gnc/entry/problem_config.hpp"
#include "gnc/models/eom_guidance.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/path_constraints.hpp"

namespace gnc::entry {

enum ExtendedState : int { kXH = 0, kXLon, kXLat, kXV, kXGamma, kXChi, kXSigma, kNumStates };
enum PathConstraint : int { kHeatFlux = 0, kDynamicPressure, kLoadFactor, kNumPath };

class TimeProblem {
 public:
  static constexpr int nx = kNumStates, nu = 1, np = kNumParams, nc = kNumPath, n_initial = 6, n_final = 3;
  static constexpr bool free_duration = true;

  // The model's planet: Planet::guidance() for Problem 6.15 as the thesis states it, or a rotating
  // planet with or without J2 (eom_guidance.hpp); a catalog records which (planet_model.hpp).
  TimeProblem(const Model& model, const ProblemConfig& config) : model_(model), cfg_(config) {}

  const Model& model() const { return model_; }
  const ProblemConfig& config() const { return cfg_; }

  template <class T>
  void dynamics(const T* x, const T* u, const T* p, T* f) const {
    T ss, cs;
    models::sin_cos(x[kXSigma], ss, cs);
    rates(x, u, p, ss, cs, f);
  }

  template <class T>
  T lagrange(const T* x, const T* u, const T*) const {
    T ss, cs;
    models::sin_cos(x[kXSigma], ss, cs);
    return lagrange_at(model_.atmosphere.eval(x[kXH]).rho, cs, x, u);
  }

  // dynamics() and lagrange() at one point, sharing the density and cos(sigma) (the optional
  // member of the problem concept that rk4_step uses): the same values as the two calls.
  template <class T>
  T dynamics_lagrange(const T* x, const T* u, const T* p, T* f) const {
    T ss, cs;
    models::sin_cos(x[kXSigma], ss, cs);
    return lagrange_at(rates(x, u, p, ss, cs, f), cs, x, u);
  }

  template <class T>
  T mayer(const T* xf, const T&, const T*) const {
    const T dv = xf[kXV] - cfg_.target_velocity;
    return dv * dv * (cfg_.weights.terminal_velocity / cfg_.normalisation.terminal_velocity);  // (6.16a)
  }

  template <class T>
  void initial(const T* x0, const T* p, T* psi) const {
    for (int j = 0; j < 6; ++j) psi[j] = p[kHs + j] - x0[j];  // (6.16c)
  }

  template <class T>
  void final(const T* xf, const T* p, T* psi) const {
    for (int j = 0; j < 3; ++j) psi[j] = p[kHf + j] - xf[j];  // (6.16d)
  }

  template <class T>
  void path(const T* x, const T*, const T* p, T* c) const {
    const PerturbedModel<T> m = perturbed_model(model_, p[kDL], p[kDD], p[kDM]);
    const models::GuidanceAero<T> a = models::guidance_aero(m, x[kXH], x[kXV]);  // air speed v: no wind
    path_at(a.rho, a.drag, a.lift, x, c);
  }

  // dynamics() and path() at one point, sharing the density, D and L (the optional member of
  // the problem concept that G(z, p) uses): the same values as the two calls.
  template <class T>
  void dynamics_path(const T* x, const T* u, const T* p, T* f, T* c) const {
    T ss, cs;
    models::sin_cos(x[kXSigma], ss, cs);
    const models::GuidanceRates<T> r = rates_full(x, u, p, ss, cs, f);
    path_at(r.rho, r.drag, r.lift, x, c);
  }

  template <class T>
  T duration(const T*) const { return T(0.0); }  // free duration: unused

  // Heat flux (2.26) with the nominal density [W/m^2].
  template <class T>
  T heat_flux(const T* x) const {
    return models::heat_flux(model_.atmosphere.eval(x[kXH]).rho, x[kXV], model_.vehicle.nose_radius);
  }

 private:
  // f = t_d-free rates (6.16b) through the guidance EOM (the model's planet, no wind); returns
  // the density at x for the Lagrange term.
  template <class T>
  T rates(const T* x, const T* u, const T* p, const T& sin_sigma, const T& cos_sigma, T* f) const {
    return rates_full(x, u, p, sin_sigma, cos_sigma, f).rho;
  }

  // The same, returning what guidance_rates gives beside the rates (density, D, L).
  template <class T>
  models::GuidanceRates<T> rates_full(const T* x, const T* u, const T* p, const T& sin_sigma, const T& cos_sigma,
                                      T* f) const {
    const PerturbedModel<T> m = perturbed_model(model_, p[kDL], p[kDD], p[kDM]);
    models::StateVector<T> s;
    s << x[kXH], x[kXLon], x[kXLat], x[kXV], x[kXGamma], x[kXChi];
    const models::GuidanceRates<T> r = models::guidance_rates(m, s, sin_sigma, cos_sigma);  // (6.16b)
    for (int j = 0; j < 6; ++j) f[j] = r.dx[j];
    f[kXSigma] = u[0];
    return r;
  }

  // c of (6.16e) at x from the nominal density and the perturbed D and L there.
  template <class T>
  void path_at(const T& rho, const T& drag, const T& lift, const T* x, T* c) const {
    const PathLimits& lim = cfg_.limits;
    c[kHeatFlux] = models::heat_flux(rho, x[kXV], model_.vehicle.nose_radius) / lim.heat_flux - 1.0;  // (6.16e)
    c[kDynamicPressure] = models::dynamic_pressure(rho, x[kXV]) / lim.dynamic_pressure - 1.0;        // (6.16e)
    c[kLoadFactor] = models::load_factor(drag, lift) / lim.load_factor - 1.0;                        // (6.16e)
  }

  // The integrand of (6.16a) at x with the nominal density rho there and c = cos(sigma).
  template <class T>
  T lagrange_at(const T& rho, const T& c, const T* x, const T* u) const {
    const Weights& w = cfg_.weights;
    const Normalisation& n = cfg_.normalisation;
    const T q = models::heat_flux(rho, x[kXV], model_.vehicle.nose_radius) / n.heat_flux_ref;
    const T r = u[0] / models::kDegToRad;  // [deg/s]
    return q * q * (w.heat / n.heat) + c * c * (w.vertical_lift / n.vertical_lift) +
           r * r * (w.bank_rate / n.bank_rate);  // (6.16a)
  }

  Model model_;
  ProblemConfig cfg_;
};

}  // namespace gnc::entry
