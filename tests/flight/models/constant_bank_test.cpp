// Constant-bank corridor check from the Table 6.1 entry state: the calibrated margin
// (docs/models.md) under the nominal, cold and warm atmospheres.
#include <gtest/gtest.h>

#include "gnc/models/constant_bank.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;

namespace {
gm::EntryModel<gm::AtmosphereTable, gm::AeroTable> model(gm::AtmosphereVariant v, const gm::Planet& p) {
  return gm::make_entry_model(p, gm::Vehicle{}, gm::make_atmosphere(v), gm::AeroTable::representative());
}
}  // namespace

TEST(ConstantBank, NominalCorridorHasTheCalibratedMargin) {
  const gm::StateVector<double> x0 = gm::EntryState{}.vector();
  for (bool rotating : {false, true}) {
    const gm::Planet p = rotating ? gm::Planet::simulation() : gm::Planet::guidance();
    const auto m = model(gm::AtmosphereVariant::Nominal, p);
    const gm::BankSweepResult s = gm::sweep_constant_bank(m, x0, 2.0 * gm::kDegToRad);
    ASSERT_TRUE(s.any_reached);
    // Lowest reachable velocity at 10 km: 425-436 m/s, feasible against v_f <= 450 m/s and
    // near the 430 m/s target; reached with a moderate bank.
    EXPECT_GT(s.best_velocity, 425.0) << rotating;
    EXPECT_LT(s.best_velocity, 436.0) << rotating;
    EXPECT_GT(s.best_bank, 20.0 * gm::kDegToRad);
    EXPECT_LT(s.best_bank, 50.0 * gm::kDegToRad);
    const gm::ConstantBankResult up = gm::fly_constant_bank(m, x0, 0.0);
    const gm::ConstantBankResult b60 = gm::fly_constant_bank(m, x0, 60.0 * gm::kDegToRad);
    ASSERT_TRUE(up.reached && b60.reached);
    EXPECT_GT(up.velocity, s.best_velocity + 5.0);
    EXPECT_GT(b60.velocity, 500.0);
    EXPECT_NEAR(up.final_state[gm::kH], 10e3, 1e-3);
    // Path limits of Table 6.2 hold on the lift-up flight.
    EXPECT_LT(up.max_heat_flux, 1600e3);
    EXPECT_LT(up.max_dynamic_pressure, 17e3);
    EXPECT_LT(up.max_load_factor, 15.0);
  }
}

TEST(ConstantBank, ColdAndWarmStayFlyable) {
  const gm::StateVector<double> x0 = gm::EntryState{}.vector();
  for (auto v : {gm::AtmosphereVariant::ColdClear, gm::AtmosphereVariant::WarmDusty}) {
    const gm::BankSweepResult s = gm::sweep_constant_bank(model(v, gm::Planet::simulation()), x0, 3.0 * gm::kDegToRad);
    ASSERT_TRUE(s.any_reached);
    EXPECT_LT(s.best_velocity, 445.0) << gm::to_string(v);
  }
}

// A 10 % thinner atmosphere (everywhere) leaves no constant bank reaching 450 m/s: the corridor
// is as narrow as the thesis says (Section 6.3.2).
TEST(ConstantBank, TenPercentThinnerAtmosphereIsInfeasible) {
  const gm::AtmosphereTable n = gm::make_atmosphere(gm::AtmosphereVariant::Nominal);
  std::vector<double> rho = n.densities();
  for (double& r : rho) r *= 0.9;
  gm::AtmosphereTable thin;
  ASSERT_TRUE(thin.fit(n.altitudes(), rho, n.sound_speeds()));
  const auto m = gm::make_entry_model(gm::Planet::guidance(), gm::Vehicle{}, thin, gm::AeroTable::representative());
  const gm::BankSweepResult s = gm::sweep_constant_bank(m, gm::EntryState{}.vector(), 3.0 * gm::kDegToRad);
  EXPECT_GT(s.best_velocity, 450.0);
}

TEST(ConstantBank, StepSizeConverged) {
  const auto m = model(gm::AtmosphereVariant::Nominal, gm::Planet::guidance());
  gm::FlightOptions fine;
  fine.dt = 0.025;
  const double a = gm::fly_constant_bank(m, gm::EntryState{}.vector(), 0.6).velocity;
  const double b = gm::fly_constant_bank(m, gm::EntryState{}.vector(), 0.6, fine).velocity;
  EXPECT_NEAR(a, b, 0.01);
}

TEST(ConstantBank, SkipOutIsNotReached) {
  const auto m = model(gm::AtmosphereVariant::Nominal, gm::Planet::guidance());
  gm::EntryState e;
  e.gamma = -3.0 * gm::kDegToRad;  // too shallow: the lift-up capsule skips out
  const gm::ConstantBankResult r = gm::fly_constant_bank(m, e.vector(), 0.0);
  EXPECT_FALSE(r.reached);
}
