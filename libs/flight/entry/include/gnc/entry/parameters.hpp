// The perturbation parameter vector of the entry problem, thesis (6.12a), in the thesis's order:
//   p = (dL, dD, dm, h_s, lambda_s, phi_s, v_s, gamma_s, chi_s, h_f, lambda_f, phi_f)
// Units (SI, radians), no scaling inside p (the NLP is scaled by Appendix F instead):
//   dL, dD  relative lift and drag perturbation [-]           (6.16f, 6.16g): L = L_r (1 + dL) m0/(m0 + dm)
//   dm      mass perturbation [kg]                             (6.16f, 6.16g)
//   h_s, v_s           initial altitude [m], speed [m/s]       (6.16c)
//   lambda_s, phi_s    initial longitude, latitude [rad]       (6.16c)
//   gamma_s, chi_s     initial flight-path angle, heading [rad](6.16c)
//   h_f, lambda_f, phi_f  terminal altitude [m], longitude and latitude [rad] (6.16d)
// The state entries are absolute values (not deviations): a sub-problem of Algorithm 2 starting
// at the nominal state x(t_i) has p0_i = (0, 0, 0, x(t_i), target), the same NLP at another p.
#pragma once

#include <Eigen/Core>

#include "gnc/models/constant_bank.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::entry {

enum Param : int {
  kDL = 0, kDD, kDM, kHs, kLons, kLats, kVs, kGammas, kChis, kHf, kLonf, kLatf, kNumParams
};

// Terminal position of the parachute opening point (Table 6.1).
struct TerminalTarget {
  double h = 10000.0;                         // [m]
  double lon = 11.3 * models::kDegToRad;      // [rad]
  double lat = 23.3 * models::kDegToRad;      // [rad]
};

const char* parameter_name(int j);  // "dL", ..., "phi_f"; "?" outside 0..kNumParams-1
const char* parameter_unit(int j);  // "-", "kg", "m", "rad", "m/s"

// p0 = (0, 0, 0, x_s, target).
Eigen::VectorXd nominal_parameters(const models::EntryState& entry, const TerminalTarget& target);

// p from a navigation estimate: the estimated state, the target, and the EKF factors
// (parameter_ekf.hpp: kL, kD and km = (m0 + dm)/m0) as dL = kL/km - 1, dD = kD/km - 1, dm = 0.
// Decision (docs/two_dof.md "Model factors"): the problem depends on dL, dD, dm only through
// (1 + dL) m0/(m0 + dm) and (1 + dD) m0/(m0 + dm) (6.16f, 6.16g), so this p is the same NLP as
// (kL - 1, kD - 1, (km - 1) m0). The EKF cannot observe km apart from kL and kD and drifts
// along that direction (closed loop: kL, kD, km all near 0.15 at 100 s, ratios near 1); Theta's
// Taylor step is linear in p and would take that drift as an 85 % drag change. nominal_mass_kg
// is therefore not needed; it is kept in the signature for the callers.
Eigen::VectorXd parameters_from_estimate(const msg::NavEstimate& nav, const TerminalTarget& target,
                                         double nominal_mass_kg);

}  // namespace gnc::entry
