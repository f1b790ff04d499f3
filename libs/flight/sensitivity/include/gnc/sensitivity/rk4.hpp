// One classical Runge-Kutta step of the normalised dynamics x' = t_d f(x, u, p) (4.73b) with
// linearly interpolated controls (Remark 4.84): u(tau_i + h/2) = (u_i + u_{i+1}) / 2. The
// Lagrange term is integrated as an extra quadrature state q' = t_d l(x, u, p) by the same
// step, so the objective is consistent with the integrated trajectory.
#pragma once

#include <array>
#include <type_traits>
#include <utility>

#include "gnc/sensitivity/problem.hpp"

namespace gnc::sensitivity {

template <class Problem, class T, class = void>
struct HasDynamicsLagrange : std::false_type {};
template <class Problem, class T>
struct HasDynamicsLagrange<Problem, T,
                           std::void_t<decltype(std::declval<const Problem&>().dynamics_lagrange(
                               std::declval<const T*>(), std::declval<const T*>(),
                               std::declval<const T*>(), std::declval<T*>()))>> : std::true_type {};

// f = f(x, u, p) and the returned l(x, u, p): one call of the problem's dynamics_lagrange if it
// has one (problem.hpp), else dynamics and lagrange.
template <class Problem, class T>
T rates_and_lagrange(const Problem& pb, const T* x, const T* u, const T* p, T* f) {
  if constexpr (HasDynamicsLagrange<Problem, T>::value) {
    return pb.dynamics_lagrange(x, u, p, f);
  } else {
    pb.dynamics(x, u, p, f);
    return pb.lagrange(x, u, p);
  }
}

template <class Problem, class T>
void rk4_step(const Problem& pb, const T* x, const T* u0, const T* u1, const T* p, const T& td,
              double h, T* x_next, T& q_inc) {
  constexpr int nx = Problem::nx;
  constexpr int nu = Problem::nu;
  std::array<T, nu> um;  // sized by the problem's dimensions, as in rk4_state_step
  std::array<T, nx> xs, f1, f2, f3, f4;
  for (int j = 0; j < nu; ++j) um[j] = (u0[j] + u1[j]) * 0.5;
  const T a = td * (0.5 * h);
  const T b = td * h;
  const T l1 = rates_and_lagrange(pb, x, u0, p, f1.data());
  for (int j = 0; j < nx; ++j) xs[j] = x[j] + a * f1[j];
  const T l2 = rates_and_lagrange(pb, xs.data(), um.data(), p, f2.data());
  for (int j = 0; j < nx; ++j) xs[j] = x[j] + a * f2[j];
  const T l3 = rates_and_lagrange(pb, xs.data(), um.data(), p, f3.data());
  for (int j = 0; j < nx; ++j) xs[j] = x[j] + b * f3[j];
  const T l4 = rates_and_lagrange(pb, xs.data(), u1, p, f4.data());
  const T c = td * (h / 6.0);
  for (int j = 0; j < nx; ++j) x_next[j] = x[j] + c * (f1[j] + 2.0 * f2[j] + 2.0 * f3[j] + f4[j]);
  q_inc = c * (l1 + 2.0 * l2 + 2.0 * l3 + l4);
}

template <class Problem, class T, class = void>
struct HasDynamicsPath : std::false_type {};
template <class Problem, class T>
struct HasDynamicsPath<Problem, T,
                       std::void_t<decltype(std::declval<const Problem&>().dynamics_path(
                           std::declval<const T*>(), std::declval<const T*>(), std::declval<const T*>(),
                           std::declval<T*>(), std::declval<T*>()))>> : std::true_type {};

// f = f(x, u, p) and c = c(x, u, p): one call of the problem's dynamics_path if it has one
// (problem.hpp), else dynamics and path.
template <class Problem, class T>
void rates_and_path(const Problem& pb, const T* x, const T* u, const T* p, T* f, T* c) {
  if constexpr (HasDynamicsPath<Problem, T>::value) {
    pb.dynamics_path(x, u, p, f, c);
  } else {
    pb.dynamics(x, u, p, f);
    pb.path(x, u, p, c);
  }
}

// The state part of rk4_step without the Lagrange quadrature, for G(z, p), which does not need
// it: the problem's dynamics alone give the same f, so x_next equals rk4_step's bit for bit.
// With c non-null, the path constraints c(x, u0, p) at the step's start (the point of its first
// stage) are written there too, sharing the problem's work between the two (rates_and_path).
template <class Problem, class T>
void rk4_state_step(const Problem& pb, const T* x, const T* u0, const T* u1, const T* p, const T& td,
                    double h, T* x_next, T* c = nullptr) {
  constexpr int nx = Problem::nx;
  constexpr int nu = Problem::nu;
  // Sized by the problem's dimensions (constants of the concept), so the compiler sees that
  // dynamics() writes every rate read below: no value-initialisation (a memset per array).
  std::array<T, nu> um;
  std::array<T, nx> xs, f1, f2, f3, f4;
  for (int j = 0; j < nu; ++j) um[j] = (u0[j] + u1[j]) * 0.5;
  const T a = td * (0.5 * h);
  const T b = td * h;
  if (c)
    rates_and_path(pb, x, u0, p, f1.data(), c);
  else
    pb.dynamics(x, u0, p, f1.data());
  for (int j = 0; j < nx; ++j) xs[j] = x[j] + a * f1[j];
  pb.dynamics(xs.data(), um.data(), p, f2.data());
  for (int j = 0; j < nx; ++j) xs[j] = x[j] + a * f2[j];
  pb.dynamics(xs.data(), um.data(), p, f3.data());
  for (int j = 0; j < nx; ++j) xs[j] = x[j] + b * f3[j];
  pb.dynamics(xs.data(), u1, p, f4.data());
  const T cc = td * (h / 6.0);
  for (int j = 0; j < nx; ++j) x_next[j] = x[j] + cc * (f1[j] + 2.0 * f2[j] + 2.0 * f3[j] + f4[j]);
}

}  // namespace gnc::sensitivity
