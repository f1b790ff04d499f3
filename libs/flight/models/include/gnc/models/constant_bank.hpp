// Constant-bank flights from the entry interface down to a final altitude (corridor check).
// fly_constant_bank integrates the time-domain EOM with fixed-step RK4 at constant bank
// (rotation and J2 as the model's Planet flags say, no wind) until the altitude falls to
// h_final (the last step is shortened to land on h_final), and returns the velocity there.
// sweep_constant_bank repeats it for banks 0..180 deg and reports the lowest velocity.
#pragma once

#include <vector>

#include "gnc/models/constants.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/path_constraints.hpp"
#include "gnc/models/rk4.hpp"
#include "gnc/models/state.hpp"

namespace gnc::models {

// Entry interface point, Table 6.1.
struct EntryState {
  double h = 120000.0;
  double lon = 0.0;
  double lat = 25.0 * kDegToRad;
  double v = 5440.8;
  double gamma = -14.5 * kDegToRad;
  double chi = 97.4 * kDegToRad;

  StateVector<double> vector() const {
    StateVector<double> x;
    x << h, lon, lat, v, gamma, chi;
    return x;
  }
};

struct ConstantBankResult {
  bool reached = false;           // false: skipped out (h above start), too slow or too long
  double velocity = 0.0;          // at h_final [m/s]
  double time = 0.0;              // [s]
  double max_heat_flux = 0.0;     // [W/m^2] (2.26)
  double max_dynamic_pressure = 0.0;  // [Pa] (2.27)
  double max_load_factor = 0.0;   // (2.28)
  StateVector<double> final_state = StateVector<double>::Zero();
};

struct FlightOptions {
  double h_final = 10000.0;   // [m]
  double dt = 0.1;            // RK4 step [s]
  double max_time = 2000.0;   // [s]
  double min_velocity = 10.0; // stop (not reached) below this speed [m/s]
};

template <class Atmo, class Aero>
ConstantBankResult fly_constant_bank(const EntryModel<Atmo, Aero>& m,
                                     const StateVector<double>& x0, double sigma,
                                     const FlightOptions& o = FlightOptions{}) {
  const auto f = [&](double, const StateVector<double>& x) { return time_rates(m, x, sigma); };
  ConstantBankResult res;
  StateVector<double> x = x0;
  double t = 0.0;
  const auto track = [&](const StateVector<double>& s) {
    const auto a = aero_state(m, s, Vector3<double>(Vector3<double>::Zero()));
    const double q = heat_flux(a.rho, a.v_air_norm, m.vehicle.nose_radius);
    const double d = dynamic_pressure(a.rho, a.v_air_norm);
    const double n = load_factor(a.drag, a.lift);
    if (q > res.max_heat_flux) res.max_heat_flux = q;
    if (d > res.max_dynamic_pressure) res.max_dynamic_pressure = d;
    if (n > res.max_load_factor) res.max_load_factor = n;
  };
  track(x);
  while (t < o.max_time) {
    StateVector<double> xn = rk4_step(f, t, x, o.dt);
    if (xn[kH] <= o.h_final) {
      // Shorten the last step: secant iterations on the step length for h = h_final.
      double lo = 0.0, hi = o.dt, h_lo = x[kH] - o.h_final, h_hi = xn[kH] - o.h_final;
      for (int it = 0; it < 30 && hi - lo > 1e-9; ++it) {
        double s = lo + (hi - lo) * h_lo / (h_lo - h_hi);
        if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
        const StateVector<double> xs = rk4_step(f, t, x, s);
        const double hs = xs[kH] - o.h_final;
        if (hs > 0.0) { lo = s; h_lo = hs; } else { hi = s; h_hi = hs; }
        xn = xs;
        if (hs == 0.0) { lo = hi = s; }
      }
      res.reached = true;
      res.time = t + hi;
      res.final_state = xn;
      res.velocity = xn[kV];
      track(xn);
      return res;
    }
    x = xn;
    t += o.dt;
    track(x);
    if (x[kH] > x0[kH] || x[kV] < o.min_velocity) break;
  }
  res.time = t;
  res.final_state = x;
  res.velocity = x[kV];
  return res;
}

struct BankSweepResult {
  std::vector<double> banks;       // [rad]
  std::vector<double> velocities;  // at h_final [m/s]; reached flights only count for best
  std::vector<bool> reached;
  double best_bank = 0.0;          // [rad]
  double best_velocity = 0.0;      // [m/s] lowest reached velocity (0 if none reached)
  bool any_reached = false;
};

template <class Atmo, class Aero>
BankSweepResult sweep_constant_bank(const EntryModel<Atmo, Aero>& m, const StateVector<double>& x0,
                                    double step = 1.0 * kDegToRad,
                                    const FlightOptions& o = FlightOptions{}) {
  BankSweepResult out;
  const int n = static_cast<int>(kPi / step + 0.5);
  for (int i = 0; i <= n; ++i) {
    const double bank = i == n ? kPi : static_cast<double>(i) * step;
    const ConstantBankResult r = fly_constant_bank(m, x0, bank, o);
    out.banks.push_back(bank);
    out.velocities.push_back(r.velocity);
    out.reached.push_back(r.reached);
    if (r.reached && (!out.any_reached || r.velocity < out.best_velocity)) {
      out.any_reached = true;
      out.best_velocity = r.velocity;
      out.best_bank = bank;
    }
  }
  return out;
}

}  // namespace gnc::models
