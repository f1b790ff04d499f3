// The environment simulation's truth: 3.5 degrees of freedom (Section 6.5.1). Translational
// motion over the rotating planet with J2 (2.15, 2.17 via gnc_models), perturbed atmosphere,
// aerodynamics, mass and wind, and the bank angle realised through the attitude loop. It is
// integrated with CVODE one lockstep step at a time, the bank command held over the step.
// docs/simulation.md describes the tolerances and their convergence.
#pragma once

#include <cstdint>
#include <memory>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_perturbation.hpp"
#include "gnc/models/entry_model.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/random/random_source.hpp"
#include "gnc/scenario/scenario.hpp"
#include "gnc/guidance/attitude_loop.hpp"
#include "gnc/sim/cvode_integrator.hpp"
#include "gnc/sim/truth_rates.hpp"
#include "gnc/sim/wind_profile.hpp"

namespace gnc::sim {

using TruthModel = models::EntryModel<models::PerturbedAtmosphere, models::PerturbedAero>;

// The truth model a scenario describes (tables loaded, perturbations applied).
TruthModel make_truth_model(const scenario::Scenario& s);
WindProfile make_wind(const scenario::Scenario& s);
guidance::AttitudeLoopConfig make_attitude_config(const scenario::Attitude& a);
// Entry state of the scenario with its perturbation offsets, SI units.
models::StateVector<double> entry_state(const scenario::Scenario& s);
// The scenario's planet: Planet::simulation() with the scenario's rotation and J2 switches.
models::Planet scenario_planet(const scenario::Scenario& s);

class EnvironmentSimulation {
 public:
  explicit EnvironmentSimulation(const scenario::Scenario& s);

  uint32_t tick() const { return tick_; }
  double time_s() const { return tick_ * step_s_; }
  double step_s() const { return step_s_; }
  // Truth at the current tick (derived quantities included).
  msg::TruthState truth() const;
  // Accelerometer sample at the current tick (draws the IMU noise: call once per tick).
  msg::ImuSample imu();
  // Integrates one step with the bank command held; the tick advances by one.
  void step(double bank_cmd_rad);
  const Eigen::VectorXd& state() const { return integrator_.state(); }
  CvodeStats integrator_stats() const { return integrator_.stats(); }

 private:
  void rhs(const Eigen::VectorXd& x, Eigen::VectorXd& dx) const;

  TruthModel model_;
  WindProfile wind_;
  guidance::AttitudeLoopConfig attitude_;
  double step_s_;
  double bank_cmd_ = 0.0;
  uint32_t tick_ = 0;
  double imu_drag_sigma_, imu_lift_sigma_;
  random::RandomSource imu_noise_;
  CvodeIntegrator integrator_;
};

}  // namespace gnc::sim
