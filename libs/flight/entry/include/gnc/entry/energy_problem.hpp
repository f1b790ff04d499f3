// Thesis Problem 6.21: the entry problem with normalised specific energy tau_e in [0, 1] over
// [E_s, E_f] as independent variable, in the problem concept of gnc/sensitivity/problem.hpp.
// Same state, control, parameters, boundary conditions and path constraints as TimeProblem;
// the engine's "duration" is E_d = E_f - E_s [J/kg] (negative), free.
//   x' = E_d dx/dE: translational part from models::energy_rates (2.23-2.25, non-rotating,
//        central gravity), sigma' = E_d sigma_dot dt/dE = -E_d sigma_dot / (v D)      (6.22b)
//   objective: the time-domain integrand times dt/dE = -1/(v D) (2.21), so the engine's
//        E_d int l dtau_e is exactly int l dt (decision: the exact change of variable instead of
//        the trapezoidal time quadrature (6.19, 6.20), same optimisation goal)           (6.22a)
#pragma once

#include "gnc/entry/time_problem.hpp"
#include "gnc/models/eom_energy.hpp"

namespace gnc::entry {

class EnergyProblem {
 public:
  static constexpr int nx = kNumStates, nu = 1, np = kNumParams, nc = kNumPath, n_initial = 6, n_final = 3;
  static constexpr bool free_duration = true;

  EnergyProblem(const Model& model, const ProblemConfig& config) : time_(model, config) {}

  const Model& model() const { return time_.model(); }
  const ProblemConfig& config() const { return time_.config(); }
  const TimeProblem& time_problem() const { return time_; }

  template <class T>
  void dynamics(const T* x, const T* u, const T* p, T* f) const {
    const PerturbedModel<T> m = perturbed_model(model(), p[kDL], p[kDD], p[kDM]);
    models::StateVector<T> s;
    s << x[kXH], x[kXLon], x[kXLat], x[kXV], x[kXGamma], x[kXChi];
    const models::StateVector<T> r = models::energy_rates(m, s, x[kXSigma]);  // (6.22b)
    for (int j = 0; j < 6; ++j) f[j] = r[j];
    f[kXSigma] = u[0] * time_per_energy(x, p);  // (6.22b)
  }

  template <class T>
  T lagrange(const T* x, const T* u, const T* p) const {
    return time_.lagrange(x, u, p) * time_per_energy(x, p);  // (6.22a) with dt = dE / (-v D)
  }

  template <class T>
  T mayer(const T* xf, const T& ed, const T* p) const { return time_.mayer(xf, ed, p); }
  template <class T>
  void initial(const T* x0, const T* p, T* psi) const { time_.initial(x0, p, psi); }
  template <class T>
  void final(const T* xf, const T* p, T* psi) const { time_.final(xf, p, psi); }
  template <class T>
  void path(const T* x, const T* u, const T* p, T* c) const { time_.path(x, u, p, c); }
  template <class T>
  T duration(const T*) const { return T(0.0); }  // free: E_d is a variable

  // dt/dE = -1/(v D) (2.21), D with the perturbation model.
  template <class T>
  T time_per_energy(const T* x, const T* p) const {
    const PerturbedModel<T> m = perturbed_model(model(), p[kDL], p[kDD], p[kDM]);
    return -1.0 / (x[kXV] * models::guidance_aero(m, x[kXH], x[kXV]).drag);  // air speed v: no wind
  }

 private:
  TimeProblem time_;
};

}  // namespace gnc::entry
