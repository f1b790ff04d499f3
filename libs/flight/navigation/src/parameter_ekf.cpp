#include "gnc/navigation/parameter_ekf.hpp"

#include <Eigen/LU>

namespace gnc::navigation {

ParameterEkf::ParameterEkf(const ParameterEkfConfig& c) : c_(c) {
  p_.setOnes();
  P_ = Eigen::Matrix3d::Identity() * c.initial_variance;
}

bool ParameterEkf::update(double lift_meas, double drag_meas, double lift_model, double drag_model) {
  P_.diagonal().array() += c_.process_noise;  // random-walk prediction
  if (!(drag_model > c_.min_model_drag_mps2)) return false;
  const double kL = p_[0], kD = p_[1], km = p_[2];
  // Measurement model h(p) = (kL/km L_model, kD/km D_model) (6.10) and its Jacobian H.
  Eigen::Vector2d h(kL / km * lift_model, kD / km * drag_model);
  Eigen::Matrix<double, 2, 3> H;
  H << lift_model / km, 0.0, -kL * lift_model / (km * km),
       0.0, drag_model / km, -kD * drag_model / (km * km);
  const Eigen::Vector2d y = Eigen::Vector2d(lift_meas, drag_meas) - h;
  const double r = c_.measurement_noise_mps2 * c_.measurement_noise_mps2;
  const Eigen::Matrix2d S = H * P_ * H.transpose() + r * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 3, 2> K = P_ * H.transpose() * S.inverse();
  p_ += K * y;
  // Joseph form keeps P symmetric positive definite.
  const Eigen::Matrix3d IKH = Eigen::Matrix3d::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + r * K * K.transpose();
  return true;
}

}  // namespace gnc::navigation
