#include "gnc/sim/environment_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/constants.hpp"

using namespace gnc;

namespace {
scenario::Scenario vacuum_non_rotating() {
  scenario::Scenario s;
  s.planet.rotation = false;
  s.planet.j2 = false;
  s.vehicle.reference_area_m2 = 0.0;  // no aerodynamic force
  return s;
}

// Flies a constant bank command for n steps; returns the truth at the end.
msg::TruthState fly(sim::EnvironmentSimulation& sim, double bank_rad, int n) {
  for (int k = 0; k < n; ++k) sim.step(bank_rad);
  return sim.truth();
}
}  // namespace

// Central gravity, no drag, no rotation: the specific energy (2.20) is a constant of motion;
// CVODE at the default tolerances keeps it to 1e-9 relative over a 60 s ballistic arc.
TEST(EnvironmentSimulation, EnergyConservedWithoutDragAndRotation) {
  scenario::Scenario s = vacuum_non_rotating();
  sim::EnvironmentSimulation sim(s);
  const double e0 = sim.truth().energy_jkg;
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    sim.step(0.3);
    worst = std::max(worst, std::fabs(sim.truth().energy_jkg - e0) / std::fabs(e0));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(sim.truth().altitude_m, s.entry.altitude_m - 60000.0);  // it did fall
}

// Convergence of the truth integration: the state after 150 s of the entry (through the drag
// peak) at the default tolerances differs from a 100 times tighter integration by less than a
// centimetre and a millimetre per second (measured: 3 mm, 0.08 mm/s; docs/simulation.md).
TEST(EnvironmentSimulation, DefaultTolerancesAreConverged) {
  scenario::Scenario s;
  scenario::Scenario tight = s;
  tight.simulation.rtol = s.simulation.rtol / 100;
  tight.simulation.atol = s.simulation.atol / 100;
  sim::EnvironmentSimulation a(s), b(tight);
  const msg::TruthState ta = fly(a, 50 * models::kDegToRad, 1500);
  const msg::TruthState tb = fly(b, 50 * models::kDegToRad, 1500);
  const double r = models::kMarsRadius;
  EXPECT_LT(std::fabs(ta.altitude_m - tb.altitude_m), 1e-2);
  EXPECT_LT(std::fabs(ta.longitude_rad - tb.longitude_rad) * r, 1e-2);
  EXPECT_LT(std::fabs(ta.latitude_rad - tb.latitude_rad) * r, 1e-2);
  EXPECT_LT(std::fabs(ta.velocity_mps - tb.velocity_mps), 1e-3);
  EXPECT_LT(std::fabs(ta.bank_rad - tb.bank_rad), 1e-8);
}

// The attitude loop realises a step command with the configured limits inside CVODE.
TEST(EnvironmentSimulation, BankFollowsCommandWithinRateLimit) {
  scenario::Scenario s;
  sim::EnvironmentSimulation sim(s);
  double max_rate = 0.0;
  for (int k = 0; k < 200; ++k) {
    sim.step(60 * models::kDegToRad);
    max_rate = std::max(max_rate, std::fabs(sim.truth().bank_rate_rps));
  }
  EXPECT_NEAR(sim.truth().bank_rad, 60 * models::kDegToRad, 1e-4);
  EXPECT_LE(max_rate, s.attitude.max_rate_deg_s * models::kDegToRad * 1.001);
  EXPECT_GT(max_rate, s.attitude.max_rate_deg_s * models::kDegToRad * 0.9);  // the limit was reached
}

// Same scenario and seed, same truth and IMU samples, bit for bit; another seed changes the
// IMU noise only.
TEST(EnvironmentSimulation, DeterministicForScenarioAndSeed) {
  scenario::Scenario s;
  s.imu.drag_noise_mps2 = 0.01;
  sim::EnvironmentSimulation a(s), b(s);
  scenario::Scenario s2 = s;
  s2.seed = 2;
  sim::EnvironmentSimulation c(s2);
  for (int k = 0; k < 700; ++k) {
    const msg::ImuSample ia = a.imu(), ib = b.imu(), ic = c.imu();
    ASSERT_EQ(ia.drag_mps2, ib.drag_mps2);
    if (k == 699) {
      EXPECT_NE(ia.drag_mps2, ic.drag_mps2);
    }
    a.step(0.5);
    b.step(0.5);
    c.step(0.5);
  }
  EXPECT_EQ(a.truth().altitude_m, b.truth().altitude_m);
  EXPECT_EQ(a.truth().altitude_m, c.truth().altitude_m);
}

// Wind enters through the air-relative velocity: a tail wind lowers the dynamic pressure.
TEST(EnvironmentSimulation, TailWindLowersDynamicPressure) {
  scenario::Scenario calm;
  scenario::Scenario windy = calm;
  windy.wind.model = scenario::WindModel::Constant;
  // Heading 97.4 deg: the flight goes east; an east wind of 100 m/s is a tail wind.
  windy.wind.east_mps = 100.0;
  sim::EnvironmentSimulation a(calm), b(windy);
  const double qa = fly(a, 0.5, 700).dynamic_pressure_pa, qb = fly(b, 0.5, 700).dynamic_pressure_pa;
  EXPECT_LT(qb, qa);
}
