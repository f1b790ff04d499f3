// Atmosphere tables: reference densities, hydrostatic consistency, variant ordering,
// spline derivatives, AD.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/autodiff.hpp"
#include "gnc/models/gravity.hpp"

namespace gm = gnc::models;

namespace {
const gm::AtmosphereTable& table(gm::AtmosphereVariant v) {
  static const gm::AtmosphereTable n = gm::make_atmosphere(gm::AtmosphereVariant::Nominal);
  static const gm::AtmosphereTable c = gm::make_atmosphere(gm::AtmosphereVariant::ColdClear);
  static const gm::AtmosphereTable w = gm::make_atmosphere(gm::AtmosphereVariant::WarmDusty);
  return v == gm::AtmosphereVariant::Nominal ? n : (v == gm::AtmosphereVariant::ColdClear ? c : w);
}
const gm::AtmosphereTable& nominal() { return table(gm::AtmosphereVariant::Nominal); }
}  // namespace

// Reference values (spec README, Mars-GRAM-derived mean profile) with stated tolerances:
// 3 % at 0 and 10 km (10 km decides the corridor), 5 % at 50 km, 10 % at 100 and 120 km.
TEST(Atmosphere, NominalMatchesReferenceDensities) {
  const auto& t = nominal();
  EXPECT_NEAR(t.density(0.0) / 1.3e-2, 1.0, 0.03);
  EXPECT_NEAR(t.density(10e3) / 5.8e-3, 1.0, 0.03);
  EXPECT_NEAR(t.density(50e3) / 6.4e-5, 1.0, 0.05);
  EXPECT_NEAR(t.density(100e3) / 7.7e-8, 1.0, 0.10);
  EXPECT_NEAR(t.density(120e3) / 3.2e-9, 1.0, 0.10);
  // Mars-GRAM mean speed of sound 236 m/s at 0 km, 221 m/s at 10 km: within 5 %.
  EXPECT_NEAR(t.sound_speed(0.0) / 236.4, 1.0, 0.05);
  EXPECT_NEAR(t.sound_speed(10e3) / 220.7, 1.0, 0.05);
}

TEST(Atmosphere, TableCoversZeroTo130KmAt1Km) {
  const auto& h = nominal().altitudes();
  ASSERT_EQ(h.size(), 131u);
  EXPECT_EQ(h.front(), 0.0);
  EXPECT_EQ(h.back(), 130e3);
  EXPECT_EQ(h[57], 57e3);
}

// The table is in hydrostatic equilibrium: with p = rho R T(h) at the table knots,
// ln p(h) - ln p(0) = -int_0^h g/(R T) dh (central gravity), the integral by an independent
// 1 m trapezoidal rule.
TEST(Atmosphere, TableIsHydrostaticAndSoundSpeedIsIdealGas) {
  const gm::AtmosphereModel m = gm::atmosphere_model(gm::AtmosphereVariant::Nominal);
  const gm::Planet p = gm::Planet::guidance();
  const auto& t = nominal();
  const auto ln_p = [&](double h) { return std::log(t.density(h) * m.gas_constant * m.temperature_at(h)); };
  const auto rate = [&](double h) { return gm::central_gravity(p, h) / (m.gas_constant * m.temperature_at(h)); };
  double integral = 0.0, h = 0.0;
  for (double top : {10e3, 50e3, 100e3, 120e3, 130e3}) {
    for (; h < top - 0.5; h += 1.0) integral += 0.5 * (rate(h) + rate(h + 1.0));
    EXPECT_NEAR(ln_p(top) - ln_p(0.0), -integral, 1e-6 * integral) << top;
  }
  EXPECT_NEAR(std::exp(ln_p(0.0)), m.surface_pressure_pa, 1e-9);
  for (double h : {0.0, 20e3, 60e3, 130e3})
    EXPECT_NEAR(t.sound_speed(h), std::sqrt(m.gamma * m.gas_constant * m.temperature_at(h)), 1e-9);
}

// Cold/warm differ mainly aloft: within 2 % of nominal at 10 km, ordered cold < nominal < warm
// from 30 km up, and by more than 30 % at 120 km.
TEST(Atmosphere, VariantsDifferMainlyAloft) {
  const auto& n = nominal();
  const auto& c = table(gm::AtmosphereVariant::ColdClear);
  const auto& w = table(gm::AtmosphereVariant::WarmDusty);
  EXPECT_NEAR(c.density(10e3) / n.density(10e3), 1.0, 0.02);
  EXPECT_NEAR(w.density(10e3) / n.density(10e3), 1.0, 0.02);
  for (double h = 30e3; h <= 130e3; h += 5e3) {
    EXPECT_LT(c.density(h), n.density(h)) << h;
    EXPECT_LT(n.density(h), w.density(h)) << h;
  }
  EXPECT_LT(c.density(120e3) / n.density(120e3), 0.7);
  EXPECT_GT(w.density(120e3) / n.density(120e3), 1.3);
}

TEST(Atmosphere, DerivativesMatchFiniteDifferencesAndAutoDiff) {
  const auto& t = nominal();
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  for (double h : {0.3e3, 9.7e3, 42.1e3, 88.8e3, 125.5e3, 135e3}) {
    const gm::AtmosphereValue<double> a = t.eval(h);
    const double d = 1.0;
    EXPECT_NEAR(a.drho_dh / ((t.density(h + d) - t.density(h - d)) / (2 * d)), 1.0, 1e-6) << h;
    EXPECT_NEAR(a.d2rho_dh2 / ((t.eval(h + d).drho_dh - t.eval(h - d).drho_dh) / (2 * d)), 1.0, 1e-5) << h;
    if (h < 130e3) {
      EXPECT_NEAR(a.dc_dh, (t.sound_speed(h + d) - t.sound_speed(h - d)) / (2 * d), 1e-8) << h;
      EXPECT_NEAR(a.d2c_dh2, (t.eval(h + d).dc_dh - t.eval(h - d).dc_dh) / (2 * d), 1e-9) << h;
    }
    const gm::AtmosphereValue<AD> e = t.eval(AD(h, 1, 0));
    EXPECT_NEAR(e.rho.derivatives()[0] / a.drho_dh, 1.0, 1e-12) << h;
    EXPECT_NEAR(e.c.derivatives()[0], a.dc_dh, 1e-12) << h;
  }
  // Above the table: exponential continuation (ln rho linear), sound speed held.
  EXPECT_NEAR(std::log(t.density(140e3) / t.density(135e3)),
              std::log(t.density(135e3) / t.density(130e3)), 1e-12);
  EXPECT_EQ(t.sound_speed(150e3), t.sound_speed(130e3));
}

TEST(Atmosphere, FitRejectsNonPositiveDensity) {
  gm::AtmosphereTable t;
  std::string err;
  EXPECT_FALSE(t.fit({0, 1, 2, 3}, {1, 0.5, -0.1, 0.1}, {200, 200, 200, 200}, &err));
  EXPECT_NE(err.find("row 2"), std::string::npos) << err;
}

TEST(Atmosphere, VariantNames) {
  gm::AtmosphereVariant v;
  ASSERT_TRUE(gm::parse_atmosphere_variant("warm_dusty", &v));
  EXPECT_EQ(v, gm::AtmosphereVariant::WarmDusty);
  EXPECT_STREQ(gm::to_string(gm::AtmosphereVariant::ColdClear), "cold_clear");
  EXPECT_FALSE(gm::parse_atmosphere_variant("hot", &v));
}
