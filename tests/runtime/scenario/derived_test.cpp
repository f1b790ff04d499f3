// Derived quantities: energy (2.20) against the closed form mu h / (r (r + h)), tick counts,
// perturbed entry, open-loop interpolation against hand values.
#include <gtest/gtest.h>

#include "expect_error.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::scenario::test {
namespace {

constexpr double kR = 3393940.0;    // Table 2.2
constexpr double kMu = 4.28282829e13;

TEST(Derived, SpecificEnergyMatchesTheRearrangedPotential) {
  for (double h : {0.0, 10000.0, 120000.0}) {
    for (double v : {0.0, 430.0, 5440.8}) {
      double expected = 0.5 * v * v + kMu * h / (kR * (kR + h));
      EXPECT_NEAR(specific_energy_jkg(h, v), expected, 1e-9 * std::max(1.0, expected)) << h << " " << v;
    }
  }
  // Near the surface the potential term is g0 h with g0 = mu / r^2 = 3.718 m/s^2 (to h / r).
  EXPECT_NEAR(specific_energy_jkg(100.0, 0.0), kMu / (kR * kR) * 100.0, 0.02);
}

TEST(Derived, StopEnergyIsTheTargetEnergyUnlessGiven) {
  Scenario s = parse_text("");
  EXPECT_EQ(stop_energy_jkg(s), specific_energy_jkg(10000.0, 430.0));
  EXPECT_NEAR(stop_energy_jkg(s), 92450.0 + 37071.8, 1.0);
  EXPECT_EQ(stop_energy_jkg(parse_text("stop: {energy_jkg: 123456}\n")), 123456.0);
}

// The parachute limit (docs/scenario.md, target.max_dynamic_pressure_pa): by default the
// thesis's critical velocity of 500 m/s (6.2) at the opening altitude on the nominal atmosphere.
TEST(Derived, ParachuteLimitDefaultsToTheCriticalVelocityOnTheNominalAtmosphere) {
  const Scenario s = parse_text("");
  EXPECT_FALSE(s.target.max_dynamic_pressure_pa.has_value());
  const double rho = nominal_density_at_target_kgm3(s);
  EXPECT_NEAR(rho, 5.78e-3, 0.05e-3);  // docs/models.md: 5.783e-3 kg/m3 at 10 km
  EXPECT_DOUBLE_EQ(max_dynamic_pressure_pa(s), 0.5 * rho * 500.0 * 500.0);
  EXPECT_NEAR(max_dynamic_pressure_pa(s), 722.9, 1.0);
  // Higher opening altitude, thinner air: a lower limit for the same critical velocity.
  const Scenario high = parse_text("target: {altitude_m: 12000}\n");
  EXPECT_LT(max_dynamic_pressure_pa(high), max_dynamic_pressure_pa(s));
  EXPECT_DOUBLE_EQ(max_dynamic_pressure_pa(high), 0.5 * nominal_density_at_target_kgm3(high) * 250000.0);
}

TEST(Derived, ParachuteLimitGivenOverridesAndNullRestoresTheDefault) {
  const Scenario s = parse_text("target: {max_dynamic_pressure_pa: 550}\n");
  ASSERT_TRUE(s.target.max_dynamic_pressure_pa.has_value());
  EXPECT_EQ(max_dynamic_pressure_pa(s), 550.0);
  const Scenario n = parse_text("target: {max_dynamic_pressure_pa: null}\n");
  EXPECT_FALSE(n.target.max_dynamic_pressure_pa.has_value());
  EXPECT_EQ(max_dynamic_pressure_pa(n), max_dynamic_pressure_pa(parse_text("")));
}

TEST(Derived, TickCounts) {
  Scenario s = parse_text("");
  EXPECT_EQ(step_s(s), 0.1);
  EXPECT_EQ(update_period_ticks(s), 100u);
  EXPECT_EQ(update_latency_ticks(s), 1u);
  EXPECT_EQ(tracking_every_ticks(s), 1u);
  Scenario f = parse_text(
      "simulation: {rate_hz: 20}\nguidance: {tracking: {rate_hz: 5}, trajectory_update: {period_s: 2.5, latency_s: 0.3}}\n");
  EXPECT_EQ(update_period_ticks(f), 50u);
  EXPECT_EQ(update_latency_ticks(f), 6u);
  EXPECT_EQ(tracking_every_ticks(f), 4u);
}

TEST(Derived, PerturbedEntryAddsTheOffsets) {
  Scenario s = parse_text("perturbations: {altitude_m: -500, velocity_mps: 10, flight_path_deg: 0.2, mass_kg: -50}\n");
  Entry e = perturbed_entry(s);
  EXPECT_EQ(e.altitude_m, 119500.0);
  EXPECT_EQ(e.velocity_mps, 5450.8);
  EXPECT_DOUBLE_EQ(e.flight_path_deg, -14.3);
  EXPECT_EQ(e.heading_deg, 97.4);
  EXPECT_EQ(perturbed_mass_kg(s), 1000.0);
}

TEST(Derived, OpenLoopBankInterpolatesAndHolds) {
  OpenLoop constant;
  constant.constant_bank_deg = 40.0;
  EXPECT_EQ(open_loop_bank_deg(constant, 123.0), 40.0);
  OpenLoop o = parse_text("guidance: {open_loop: {bank_deg: [[10, 20], [30, 60], [40, -20]]}}\n").guidance.open_loop;
  EXPECT_EQ(open_loop_bank_deg(o, 0.0), 20.0);
  EXPECT_EQ(open_loop_bank_deg(o, 10.0), 20.0);
  EXPECT_EQ(open_loop_bank_deg(o, 20.0), 40.0);
  EXPECT_EQ(open_loop_bank_deg(o, 30.0), 60.0);
  EXPECT_EQ(open_loop_bank_deg(o, 35.0), 20.0);
  EXPECT_EQ(open_loop_bank_deg(o, 100.0), -20.0);
}

}  // namespace
}  // namespace gnc::scenario::test
