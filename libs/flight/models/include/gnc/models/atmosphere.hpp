// Tabulated atmosphere: density and speed of sound against altitude, interpolated with
// not-a-knot cubic splines. Density is splined in ln(rho) (positive by construction):
//   rho = exp(s(h)),  rho' = rho s',  rho'' = rho (s'' + s'^2).
// Extrapolation: ln(rho) linear (exponential density) outside the table, speed of sound held.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "gnc/models/cubic_spline.hpp"

namespace gnc::models {

template <class S>
struct AtmosphereValue {
  S rho;        // density [kg/m^3]
  S drho_dh;    // d rho / dh [kg/m^4]
  S d2rho_dh2;  // d2 rho / dh2 [kg/m^5]
  S c;          // speed of sound [m/s]
  S dc_dh;      // dc/dh [1/s]
  S d2c_dh2;    // d2c/dh2 [1/(m s)]
};

// Density and speed of sound alone (the guidance model's right-hand side).
template <class S>
struct DensitySound {
  S rho;  // density [kg/m^3]
  S c;    // speed of sound [m/s]
};

class AtmosphereTable {
 public:
  AtmosphereTable() = default;

  // Fits the splines to the table (altitudes strictly increasing, >= 4 rows, rho > 0, c > 0).
  // On failure returns false and describes the problem (row index) in *error.
  bool fit(const std::vector<double>& altitude_m, const std::vector<double>& density_kgm3,
           const std::vector<double>& sound_speed_mps, std::string* error = nullptr);

  bool empty() const { return ln_rho_.empty(); }
  const std::vector<double>& altitudes() const { return ln_rho_.knots(); }
  const std::vector<double>& densities() const { return rho_; }
  const std::vector<double>& sound_speeds() const { return c_; }

  // ln(rho) and its first two derivatives.
  template <class S>
  SplineValue<S> log_density(const S& h) const { return ln_rho_.eval(h); }
  template <class S>
  SplineValue<S> sound_speed_spline(const S& h) const { return sound_.eval(h); }

  template <class S>
  AtmosphereValue<S> eval(const S& h) const {
    using std::exp;
    const CubicSpline::Location w = ln_rho_.locate(value_of(h));  // both splines share the knots
    const SplineValue<S> l = ln_rho_.eval_at(w, h);
    const SplineValue<S> a = sound_.eval_at(w, h);
    const S rho = exp(l.f);
    return {rho, rho * l.df, rho * (l.d2f + l.df * l.df), a.f, a.df, a.d2f};
  }
  // eval(h).rho and eval(h).c bit for bit, without the derivatives.
  template <class S>
  DensitySound<S> density_sound(const S& h) const {
    using std::exp;
    const CubicSpline::Location w = ln_rho_.locate(value_of(h));
    return {S(exp(ln_rho_.value_at(w, h))), sound_.value_at(w, h)};
  }
  template <class S>
  S density(const S& h) const {
    using std::exp;
    return exp(ln_rho_.value(h));
  }
  template <class S>
  S sound_speed(const S& h) const { return sound_.value(h); }

 private:
  CubicSpline ln_rho_;
  CubicSpline sound_;
  std::vector<double> rho_, c_;
};

}  // namespace gnc::models
