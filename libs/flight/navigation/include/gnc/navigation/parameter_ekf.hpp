// Extended Kalman filter for the aerodynamic model factors (Section 6.5.1, perturbation model
// (6.10)): p = (kL, kD, km) = (1 + dL, 1 + dD, 1 + dm). The sensed lift and drag accelerations
// are compared with the guidance model's, computed at the estimated state with the nominal
// mass:   L_meas = kL / km * L_model,   D_meas = kD / km * D_model.
// Only the ratios kL/km and kD/km are observable from L and D alone; km is carried with its
// prior (the thesis simplifies estimation the same way: "to demonstrate that the estimation of
// the required model parameters is feasible"). The factors are modelled as random walks.
#pragma once

#include <Eigen/Core>

namespace gnc::navigation {

struct ParameterEkfConfig {
  double process_noise = 1e-6;          // variance added per update to each factor
  double measurement_noise_mps2 = 0.01; // 1-sigma of the sensed accelerations
  double initial_variance = 0.01;       // of each factor
  double min_model_drag_mps2 = 0.5;     // updates only above this model drag (enough signal)
};

class ParameterEkf {
 public:
  explicit ParameterEkf(const ParameterEkfConfig& c);
  // One predict + update step. Returns false (estimate unchanged but for the prediction) when
  // the model drag is below the threshold.
  bool update(double lift_meas, double drag_meas, double lift_model, double drag_model);
  double lift_factor() const { return p_[0]; }
  double drag_factor() const { return p_[1]; }
  double mass_factor() const { return p_[2]; }
  const Eigen::Matrix3d& covariance() const { return P_; }

 private:
  ParameterEkfConfig c_;
  Eigen::Vector3d p_;
  Eigen::Matrix3d P_;
};

}  // namespace gnc::navigation
