// The rocket car, thesis Problem 5.19: minimum-fuel transfer of a car on a rail with engine
// efficiency loss and quadratic drag, in normalised time tau in [0, 1] with fixed duration.
//   min t_d int u^2 dtau,  r' = t_d v,  v' = t_d (u - e u|u| - c_D v|v|)         (5.19a-c)
//   psi_s = (r(0) - r_s, v(0) - v_s),  psi_f = (r(1) - r_f, v(1) - v_f)           (5.19d, e)
// Parameter p = (e, c_D, r_s, v_s, r_f, v_f, t_d), nominal (0.3, 1, 0, 0, 1, 0, 3) (5.19f).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace gnc::rocket_car {

enum Param { kE = 0, kCd, kRs, kVs, kRf, kVf, kTd, kNumParams };

struct RocketCar {
  static constexpr int nx = 2, nu = 1, np = kNumParams, nc = 0, n_initial = 2, n_final = 2;
  bool free_duration = false;

  template <class T>
  void dynamics(const T* x, const T* u, const T* p, T* f) const {
    using std::abs;
    f[0] = x[1];                                                       // (5.19b)
    f[1] = u[0] - p[kE] * u[0] * abs(u[0]) - p[kCd] * x[1] * abs(x[1]);  // (5.19c)
  }
  template <class T>
  T lagrange(const T*, const T* u, const T*) const { return u[0] * u[0]; }  // (5.19a)
  template <class T>
  T mayer(const T*, const T&, const T*) const { return T(0.0); }
  template <class T>
  void initial(const T* x0, const T* p, T* psi) const {  // (5.19d)
    psi[0] = x0[0] - p[kRs];
    psi[1] = x0[1] - p[kVs];
  }
  template <class T>
  void final(const T* xf, const T* p, T* psi) const {  // (5.19e)
    psi[0] = xf[0] - p[kRf];
    psi[1] = xf[1] - p[kVf];
  }
  template <class T>
  void path(const T*, const T*, const T*, T*) const {}
  template <class T>
  T duration(const T* p) const { return p[kTd]; }
};

// p0 of (5.19f).
inline Eigen::VectorXd nominal_parameters() {
  Eigen::VectorXd p(kNumParams);
  p << 0.3, 1.0, 0.0, 0.0, 1.0, 0.0, 3.0;
  return p;
}

inline const char* parameter_name(int j) {
  static const char* names[kNumParams] = {"e", "c_D", "r_s", "v_s", "r_f", "v_f", "t_d"};
  return j >= 0 && j < kNumParams ? names[j] : "?";
}

}  // namespace gnc::rocket_car
