// Classical fixed-step fourth-order Runge-Kutta step for any state type X supporting
// X + X and double * X (Eigen vectors, double), with f(t, x) -> X.
#pragma once

namespace gnc::models {

template <class X, class F>
X rk4_step(const F& f, double t, const X& x, double dt) {
  const X k1 = f(t, x);
  const X k2 = f(t + 0.5 * dt, X(x + (0.5 * dt) * k1));
  const X k3 = f(t + 0.5 * dt, X(x + (0.5 * dt) * k2));
  const X k4 = f(t + dt, X(x + dt * k3));
  return X(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

// n fixed steps of size dt from (t0, x0).
template <class X, class F>
X rk4_integrate(const F& f, double t0, const X& x0, double dt, long n) {
  X x = x0;
  for (long i = 0; i < n; ++i) x = rk4_step(f, t0 + static_cast<double>(i) * dt, x, dt);
  return x;
}

}  // namespace gnc::models
