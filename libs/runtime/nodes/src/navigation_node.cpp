#include "gnc/nodes/navigation_node.hpp"

#include "gnc/models/constants.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"

namespace gnc::nodes {

namespace {
constexpr uint64_t kNavigationStream = 2;
constexpr double kDeg = models::kDegToRad;

navigation::ParameterEkfConfig ekf_config(const scenario::Ekf& e) {
  navigation::ParameterEkfConfig c;
  c.process_noise = e.process_noise;
  c.measurement_noise_mps2 = e.measurement_noise_mps2;
  c.initial_variance = e.initial_variance;
  return c;
}
}  // namespace

NavigationNode::NavigationNode(const scenario::Scenario& s, bus::Bus& bus)
    : config_(s.navigation),
      bus_(bus),
      model_(make_guidance_model(s)),
      ekf_(ekf_config(s.navigation.ekf)),
      noise_(random::derive_seed(s.seed, kNavigationStream)) {
  bus_.subscribe(msg::Topic::TruthState, [this](const msg::Message& m) {
    const auto& t = std::get<msg::TruthState>(m);
    if (t.tick == next_tick_) truth_ = t;
    try_estimate();
  });
  bus_.subscribe(msg::Topic::ImuSample, [this](const msg::Message& m) {
    const auto& i = std::get<msg::ImuSample>(m);
    if (i.tick == next_tick_) imu_ = i;
    try_estimate();
  });
  bus_.subscribe(msg::Topic::RunResult, [this](const msg::Message&) { finished_ = true; });
}

void NavigationNode::start() { bus_.publish(msg::NodeStatus{id(), msg::NodeState::Ready, 0, 0, ""}); }

void NavigationNode::try_estimate() {
  if (!truth_ || !imu_) return;
  const msg::TruthState& t = *truth_;
  msg::NavEstimate n;
  n.tick = t.tick;
  n.time_s = t.time_s;
  // Truth plus white noise, drawn in a fixed order.
  n.altitude_m = t.altitude_m + noise_.normal(config_.altitude_noise_m);
  n.longitude_rad = t.longitude_rad + noise_.normal(config_.position_noise_deg * kDeg);
  n.latitude_rad = t.latitude_rad + noise_.normal(config_.position_noise_deg * kDeg);
  n.velocity_mps = t.velocity_mps + noise_.normal(config_.velocity_noise_mps);
  n.flight_path_rad = t.flight_path_rad + noise_.normal(config_.angle_noise_deg * kDeg);
  n.heading_rad = t.heading_rad + noise_.normal(config_.angle_noise_deg * kDeg);
  n.bank_rad = t.bank_rad;
  n.energy_jkg = models::specific_energy(models::Planet::guidance(), n.altitude_m, n.velocity_mps);  // (2.20)
  n.drag_mps2 = imu_->drag_mps2;
  n.lift_mps2 = imu_->lift_mps2;
  if (config_.ekf.enabled) {
    // The on-board model at the estimated state, nominal mass (6.10).
    const guidance::ModelSample s = guidance::model_point(model_, n.altitude_m, n.velocity_mps);
    ekf_.update(n.lift_mps2, n.drag_mps2, s.drag * s.cl / s.point.cd, s.drag);
    n.lift_factor = ekf_.lift_factor();
    n.drag_factor = ekf_.drag_factor();
    n.mass_factor = ekf_.mass_factor();
    n.lift_factor_var = ekf_.covariance()(0, 0);
    n.drag_factor_var = ekf_.covariance()(1, 1);
    n.mass_factor_var = ekf_.covariance()(2, 2);
  }
  truth_.reset();
  imu_.reset();
  ++next_tick_;
  bus_.publish(n);
}

std::string NavigationNode::waiting_for() const {
  std::string what = !truth_ ? "TruthState" : "";
  if (!imu_) what += std::string(what.empty() ? "" : ", ") + "ImuSample";
  what += " from environment";
  return what + " for tick " + std::to_string(next_tick_);
}

}  // namespace gnc::nodes
