// The optimal control problem in autonomous normalised form (thesis Problem 4.73 / 5.1):
//
//   min  m(x(1), t_d, p) + t_d * int_0^1 l(x, u, p) dtau                     (5.1a)
//   s.t. x' = t_d f(x, u, p)                                                  (5.1b)
//        psi_s(x(0), p) = 0,  psi_f(x(1), p) = 0                              (5.1c, 5.1d)
//        c(x, u, p) <= 0                                                      (5.1e)
//
// A problem is any class with these members (T is the scalar: double or an AD type):
//   static constexpr int nx, nu, np, nc, n_initial, n_final;  bool free_duration;
//   (compile-time constants: the RK4 work arrays are sized by them)
//   template <class T> void dynamics(const T* x, const T* u, const T* p, T* f) const;
//   template <class T> T lagrange(const T* x, const T* u, const T* p) const;
//   template <class T> T mayer(const T* xf, const T& td, const T* p) const;
//   template <class T> void initial(const T* x0, const T* p, T* psi) const;
//   template <class T> void final(const T* xf, const T* p, T* psi) const;
//   template <class T> void path(const T* x, const T* u, const T* p, T* c) const;
//   template <class T> T duration(const T* p) const;  // t_d when free_duration is false
// Optional, when the two share work (rk4_step then calls it instead of dynamics + lagrange):
//   template <class T> T dynamics_lagrange(const T* x, const T* u, const T* p, T* f) const;
//   // fills f as dynamics() and returns lagrange()
// Optional, likewise for G(z, p) (rk4_state_step then calls it at a step's first stage):
//   template <class T> void dynamics_path(const T* x, const T* u, const T* p, T* f, T* c) const;
//   // fills f as dynamics() and c as path()
// Math functions must be called unqualified after `using std::sin;` etc. so that AD types
// are found by argument-dependent lookup.
#pragma once

namespace gnc::sensitivity {

// Largest state / control / path-constraint dimension the fixed-size work arrays hold.
constexpr int kMaxDim = 16;

}  // namespace gnc::sensitivity
