// Perturbed atmosphere for simulation and Monte Carlo:
//  1. blend b in [-1, 1] between cold (-1), nominal (0) and warm (+1), linear in ln(rho) and
//     in the speed of sound on each side of nominal:
//       ln rho_b = ln rho_n + b (ln rho_w - ln rho_n)  (b >= 0),
//       ln rho_b = ln rho_n - b (ln rho_c - ln rho_n)  (b < 0);
//  2. a sinusoidal density factor f(h) = 1 + A(h) sin(2 pi h / wavelength + phase), with A(h)
//     linear in h from amplitude_entry at altitude_entry to amplitude_chute at altitude_chute
//     (held constant beyond both), so rho_p = rho_b f; derivatives by the product rule.
#pragma once

#include <cmath>
#include <string>

#include "gnc/models/altitude_taper.hpp"
#include "gnc/models/atmosphere.hpp"
#include "gnc/models/constants.hpp"

namespace gnc::models {

struct AtmospherePerturbation {
  double blend = 0.0;            // b in [-1, 1]
  double amplitude_entry = 0.0;  // A at altitude_entry (relative, e.g. 0.1 = 10 %)
  double amplitude_chute = 0.0;  // A at altitude_chute
  double altitude_entry = 120e3; // [m]
  double altitude_chute = 10e3;  // [m]
  double wavelength = 10e3;      // [m], > 0
  double phase = 0.0;            // [rad]

  // True when usable: |blend| <= 1, |amplitudes| < 1 (density stays positive), wavelength > 0,
  // all finite. Otherwise false and *error names the field.
  bool validate(std::string* error = nullptr) const {
    const auto bad = [&](const char* what) {
      if (error) *error = std::string("atmosphere perturbation: ") + what;
      return false;
    };
    if (!(std::fabs(blend) <= 1.0)) return bad("blend must be in [-1, 1]");
    if (!(std::fabs(amplitude_entry) < 1.0)) return bad("amplitude_entry must be in (-1, 1)");
    if (!(std::fabs(amplitude_chute) < 1.0)) return bad("amplitude_chute must be in (-1, 1)");
    if (!std::isfinite(altitude_entry) || !std::isfinite(altitude_chute) || !std::isfinite(phase))
      return bad("altitudes and phase must be finite");
    if (!(wavelength > 0.0) || !std::isfinite(wavelength)) return bad("wavelength must be > 0");
    return true;
  }
};

class PerturbedAtmosphere {
 public:
  PerturbedAtmosphere() = default;
  PerturbedAtmosphere(const AtmosphereTable& cold, const AtmosphereTable& nominal,
                      const AtmosphereTable& warm, const AtmospherePerturbation& p)
      : cold_(cold), nominal_(nominal), warm_(warm), p_(p) {}

  const AtmospherePerturbation& perturbation() const { return p_; }

  // Amplitude A(h) (linear between the two altitudes, held outside) and dA/dh.
  double amplitude(double h) const;

  template <class S>
  AtmosphereValue<S> eval(const S& h) const;
  template <class S>
  S density(const S& h) const { return eval(h).rho; }
  template <class S>
  S sound_speed(const S& h) const { return eval(h).c; }

 private:
  AtmosphereTable cold_, nominal_, warm_;
  AtmospherePerturbation p_;
};

inline double PerturbedAtmosphere::amplitude(double h) const {
  return altitude_taper(h, p_.altitude_chute, p_.amplitude_chute, p_.altitude_entry, p_.amplitude_entry);
}

template <class S>
AtmosphereValue<S> PerturbedAtmosphere::eval(const S& h) const {
  using std::cos;
  using std::exp;
  using std::sin;
  // 1. blend (linear in ln rho and c between nominal and the chosen side).
  const double b = p_.blend;
  const AtmosphereTable& side = b >= 0.0 ? warm_ : cold_;
  const double w = b >= 0.0 ? b : -b;
  const SplineValue<S> ln = nominal_.log_density(h);
  const SplineValue<S> cn = nominal_.sound_speed_spline(h);
  SplineValue<S> l = ln, c = cn;
  if (w != 0.0) {
    const SplineValue<S> ls = side.log_density(h);
    const SplineValue<S> cs = side.sound_speed_spline(h);
    l = {ln.f + w * (ls.f - ln.f), ln.df + w * (ls.df - ln.df), ln.d2f + w * (ls.d2f - ln.d2f)};
    c = {cn.f + w * (cs.f - cn.f), cn.df + w * (cs.df - cn.df), cn.d2f + w * (cs.d2f - cn.d2f)};
  }
  const S rho_b = exp(l.f);
  const S drho_b = rho_b * l.df;
  const S d2rho_b = rho_b * (l.d2f + l.df * l.df);
  // 2. sinusoidal factor f = 1 + A(h) sin(k h + phase), A linear in h between the altitudes.
  const double hv = value_of(h);
  const double h0 = p_.altitude_chute, h1 = p_.altitude_entry;
  const bool inside = h1 != h0 && ((hv - h0) * (hv - h1) < 0.0);
  const double slope = inside ? (p_.amplitude_entry - p_.amplitude_chute) / (h1 - h0) : 0.0;
  const S A = inside ? S(p_.amplitude_chute + slope * (h - h0)) : S(amplitude(hv) + 0.0 * h);
  const double k = 2.0 * kPi / p_.wavelength;
  const S arg = k * h + p_.phase;
  const S sn = sin(arg), cs = cos(arg);
  const S f = 1.0 + A * sn;
  const S df = slope * sn + A * k * cs;
  const S d2f = 2.0 * slope * k * cs - A * k * k * sn;
  return {rho_b * f, drho_b * f + rho_b * df, d2rho_b * f + 2.0 * drho_b * df + rho_b * d2f,
          c.f, c.df, c.d2f};
}

}  // namespace gnc::models
