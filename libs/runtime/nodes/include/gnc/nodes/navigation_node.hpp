// The navigation node: the state estimate is the truth plus seeded white noise (the thesis's
// simplification, Section 6.5.1); the lift, drag and mass factors come from the EKF fed with
// the sensed accelerations (IMU) against the on-board model at the estimated state.
// TruthState(k) + ImuSample(k) -> NavEstimate(k).
#pragma once

#include <optional>

#include "gnc/bus/bus.hpp"
#include "gnc/guidance/guidance_model.hpp"
#include "gnc/navigation/parameter_ekf.hpp"
#include "gnc/nodes/node.hpp"
#include "gnc/random/random_source.hpp"
#include "gnc/scenario/scenario.hpp"

namespace gnc::nodes {

class NavigationNode final : public Node {
 public:
  NavigationNode(const scenario::Scenario& s, bus::Bus& bus);
  msg::NodeId id() const override { return msg::NodeId::Navigation; }
  void start() override;
  bool finished() const override { return finished_; }
  std::string waiting_for() const override;

 private:
  void try_estimate();

  scenario::Navigation config_;
  bus::Bus& bus_;
  guidance::GuidanceModel model_;
  navigation::ParameterEkf ekf_;
  random::RandomSource noise_;
  std::optional<msg::TruthState> truth_;
  std::optional<msg::ImuSample> imu_;
  uint32_t next_tick_ = 0;
  bool finished_ = false;
};

}  // namespace gnc::nodes
