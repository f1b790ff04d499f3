// Aerodynamic coefficients CD(M), CL(M) of the capsule at the trim angle of attack (-12.5 deg),
// tabulated against Mach and interpolated with not-a-knot cubic splines (held constant outside
// the table). AeroTable::representative() is the project's 70-degree sphere-cone table
// (aero_table.cpp, docs/models.md).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "gnc/models/constants.hpp"
#include "gnc/models/cubic_spline.hpp"

namespace gnc::models {

template <class S>
struct AeroValue {
  S cd;      // drag coefficient
  S cl;      // lift coefficient
  S dcd_dm;  // dCD/dM
  S dcl_dm;  // dCL/dM
};

// The coefficients alone (the guidance model's right-hand side).
template <class S>
struct AeroCoefficients {
  S cd;  // drag coefficient
  S cl;  // lift coefficient
};

class AeroTable {
 public:
  AeroTable() = default;

  // Mach strictly increasing, >= 4 rows, cd > 0. False and *error on invalid input.
  bool fit(const std::vector<double>& mach, const std::vector<double>& cd,
           const std::vector<double>& cl, std::string* error = nullptr);

  // The representative 70-degree sphere-cone table (L/D about 0.2 hypersonic/supersonic).
  static AeroTable representative();

  bool empty() const { return cd_.empty(); }
  const std::vector<double>& machs() const { return cd_.knots(); }

  template <class S>
  AeroValue<S> eval(const S& mach) const {
    const CubicSpline::Location w = cd_.locate(value_of(mach));  // both splines share the knots
    const SplineValue<S> d = cd_.eval_at(w, mach);
    const SplineValue<S> l = cl_.eval_at(w, mach);
    return {d.f, l.f, d.df, l.df};
  }
  // eval(mach).cd and .cl bit for bit, without the derivatives.
  template <class S>
  AeroCoefficients<S> coefficients(const S& mach) const {
    const CubicSpline::Location w = cd_.locate(value_of(mach));
    return {cd_.value_at(w, mach), cl_.value_at(w, mach)};
  }

 private:
  CubicSpline cd_, cl_;
};

// Perturbed coefficients: C_p(M) = scale * C(M) * (1 + amplitude sin(2 pi M / wavelength + phase)),
// separately for CD and CL.
struct AeroPerturbation {
  double cd_scale = 1.0;
  double cd_amplitude = 0.0;
  double cd_wavelength = 5.0;  // in Mach, > 0
  double cd_phase = 0.0;       // [rad]
  double cl_scale = 1.0;
  double cl_amplitude = 0.0;
  double cl_wavelength = 5.0;
  double cl_phase = 0.0;

  // True when usable: scales > 0, |amplitudes| < 1, wavelengths > 0, all finite. Otherwise
  // false and *error names the field.
  bool validate(std::string* error = nullptr) const {
    const auto bad = [&](const char* what) {
      if (error) *error = std::string("aero perturbation: ") + what;
      return false;
    };
    if (!(cd_scale > 0.0) || !std::isfinite(cd_scale)) return bad("cd_scale must be > 0");
    if (!(cl_scale > 0.0) || !std::isfinite(cl_scale)) return bad("cl_scale must be > 0");
    if (!(std::fabs(cd_amplitude) < 1.0)) return bad("cd_amplitude must be in (-1, 1)");
    if (!(std::fabs(cl_amplitude) < 1.0)) return bad("cl_amplitude must be in (-1, 1)");
    if (!(cd_wavelength > 0.0) || !std::isfinite(cd_wavelength)) return bad("cd_wavelength must be > 0");
    if (!(cl_wavelength > 0.0) || !std::isfinite(cl_wavelength)) return bad("cl_wavelength must be > 0");
    if (!std::isfinite(cd_phase) || !std::isfinite(cl_phase)) return bad("phases must be finite");
    return true;
  }
};

class PerturbedAero {
 public:
  PerturbedAero() = default;
  PerturbedAero(const AeroTable& table, const AeroPerturbation& p) : table_(table), p_(p) {}

  const AeroPerturbation& perturbation() const { return p_; }

  template <class S>
  AeroValue<S> eval(const S& mach) const {
    using std::cos;
    using std::sin;
    const AeroValue<S> a = table_.eval(mach);
    const double kd = 2.0 * kPi / p_.cd_wavelength;
    const double kl = 2.0 * kPi / p_.cl_wavelength;
    const S sd = sin(kd * mach + p_.cd_phase), cd_ = cos(kd * mach + p_.cd_phase);
    const S sl = sin(kl * mach + p_.cl_phase), cl_ = cos(kl * mach + p_.cl_phase);
    const S fd = 1.0 + p_.cd_amplitude * sd, fl = 1.0 + p_.cl_amplitude * sl;
    const S dfd = p_.cd_amplitude * kd * cd_, dfl = p_.cl_amplitude * kl * cl_;
    return {p_.cd_scale * a.cd * fd, p_.cl_scale * a.cl * fl,
            p_.cd_scale * (a.dcd_dm * fd + a.cd * dfd), p_.cl_scale * (a.dcl_dm * fl + a.cl * dfl)};
  }

 private:
  AeroTable table_;
  AeroPerturbation p_;
};

}  // namespace gnc::models
