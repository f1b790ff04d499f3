// Right-hand side of the 3.5-degree-of-freedom truth: the translational rates (2.15, 2.17 via
// gnc_models, aerodynamics from the air-relative velocity) and the attitude loop. Shared by the
// environment simulation (CVODE) and the fixed-reference design flight (RK4).
#pragma once

#include <Eigen/Core>

#include "gnc/models/eom_time.hpp"
#include "gnc/guidance/attitude_loop.hpp"

namespace gnc::sim {

// Index of the simulation state: the six translational states of gnc_models, then bank angle,
// bank rate and the attitude loop's error integral.
enum SimIndex : int { kBank = 6, kBankRate = 7, kBankErrorIntegral = 8, kSimStateSize = 9 };
using SimState = Eigen::Matrix<double, kSimStateSize, 1>;

template <class Model>
SimState truth_rates(const Model& m, const models::Vector3<double>& wind_ned, const guidance::AttitudeLoopConfig& attitude,
                     double bank_cmd, const SimState& x) {
  const models::StateVector<double> xs = x.head<6>();
  const models::AeroState<double> a = models::aero_state(m, xs, wind_ned);
  SimState dx;
  dx.head<6>() = models::time_rates_from_aero(m.planet, xs, models::aero_acceleration_ned(a.v_air, a.drag, a.lift, x[kBank]));
  const guidance::AttitudeRates r = guidance::attitude_rates(attitude, bank_cmd, x[kBank], x[kBankRate], x[kBankErrorIntegral]);
  dx[kBank] = r.bank_rate;
  dx[kBankRate] = r.bank_accel;
  dx[kBankErrorIntegral] = r.error;
  return dx;
}

}  // namespace gnc::sim
