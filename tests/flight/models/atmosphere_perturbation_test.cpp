// Perturbed atmosphere: blend between variants, altitude-dependent sinusoid, derivatives.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/atmosphere_perturbation.hpp"
#include "gnc/models/autodiff.hpp"

namespace gm = gnc::models;

namespace {
struct Tables {
  gm::AtmosphereTable c = gm::make_atmosphere(gm::AtmosphereVariant::ColdClear);
  gm::AtmosphereTable n = gm::make_atmosphere(gm::AtmosphereVariant::Nominal);
  gm::AtmosphereTable w = gm::make_atmosphere(gm::AtmosphereVariant::WarmDusty);
};
const Tables& tables() {
  static const Tables t;
  return t;
}
gm::PerturbedAtmosphere make(const gm::AtmospherePerturbation& p) {
  return gm::PerturbedAtmosphere(tables().c, tables().n, tables().w, p);
}
}  // namespace

TEST(AtmospherePerturbation, BlendEndpointsAndMidpoint) {
  const Tables& t = tables();
  gm::AtmospherePerturbation p;
  for (double h : {0.0, 10e3, 55.5e3, 120e3}) {
    p.blend = 0.0;
    EXPECT_DOUBLE_EQ(make(p).density(h), t.n.density(h));
    p.blend = -1.0;
    EXPECT_NEAR(make(p).density(h) / t.c.density(h), 1.0, 1e-14);
    EXPECT_NEAR(make(p).sound_speed(h), t.c.sound_speed(h), 1e-12);
    p.blend = 1.0;
    EXPECT_NEAR(make(p).density(h) / t.w.density(h), 1.0, 1e-14);
    p.blend = 0.5;  // linear in ln rho: geometric mean
    EXPECT_NEAR(make(p).density(h) / std::sqrt(t.n.density(h) * t.w.density(h)), 1.0, 1e-14);
    p.blend = -0.25;
    EXPECT_NEAR(make(p).density(h) / (std::pow(t.n.density(h), 0.75) * std::pow(t.c.density(h), 0.25)),
                1.0, 1e-13);
  }
}

TEST(AtmospherePerturbation, SinusoidAmplitudeVariesLinearlyBetweenEntryAndChute) {
  gm::AtmospherePerturbation p;
  p.amplitude_entry = 0.2;
  p.amplitude_chute = 0.05;
  p.altitude_entry = 120e3;
  p.altitude_chute = 10e3;
  p.wavelength = 7e3;
  p.phase = 0.4;
  const gm::PerturbedAtmosphere a = make(p);
  EXPECT_DOUBLE_EQ(a.amplitude(120e3), 0.2);
  EXPECT_DOUBLE_EQ(a.amplitude(10e3), 0.05);
  EXPECT_NEAR(a.amplitude(65e3), 0.125, 1e-15);
  EXPECT_DOUBLE_EQ(a.amplitude(0.0), 0.05);
  EXPECT_DOUBLE_EQ(a.amplitude(130e3), 0.2);
  for (double h : {3e3, 10e3, 47e3, 100e3, 125e3}) {
    const double f = 1.0 + a.amplitude(h) * std::sin(2 * gm::kPi * h / 7e3 + 0.4);
    EXPECT_NEAR(a.density(h) / (tables().n.density(h) * f), 1.0, 1e-14) << h;
  }
}

TEST(AtmospherePerturbation, DerivativesMatchFiniteDifferencesAndAutoDiff) {
  gm::AtmospherePerturbation p;
  p.blend = -0.6;
  p.amplitude_entry = 0.15;
  p.amplitude_chute = 0.02;
  p.wavelength = 9e3;
  p.phase = 1.1;
  const gm::PerturbedAtmosphere a = make(p);
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  for (double h : {4.2e3, 33.3e3, 71.9e3, 118.4e3, 124.0e3}) {
    const auto v = a.eval(h);
    const double d = 0.5;
    EXPECT_NEAR(v.drho_dh / ((a.density(h + d) - a.density(h - d)) / (2 * d)), 1.0, 1e-6) << h;
    EXPECT_NEAR(v.d2rho_dh2 / ((a.eval(h + d).drho_dh - a.eval(h - d).drho_dh) / (2 * d)), 1.0, 1e-5) << h;
    EXPECT_NEAR(v.dc_dh, (a.sound_speed(h + d) - a.sound_speed(h - d)) / (2 * d), 1e-8) << h;
    const auto e = a.eval(AD(h, 1, 0));
    EXPECT_NEAR(e.rho.derivatives()[0] / v.drho_dh, 1.0, 1e-12) << h;
  }
}

TEST(AtmospherePerturbation, ValidateNamesTheBadField) {
  gm::AtmospherePerturbation p;
  std::string err;
  EXPECT_TRUE(p.validate(&err));
  p.blend = 1.5;
  EXPECT_FALSE(p.validate(&err));
  EXPECT_NE(err.find("blend"), std::string::npos) << err;
  p.blend = -1.0;
  p.wavelength = 0.0;
  EXPECT_FALSE(p.validate(&err));
  EXPECT_NE(err.find("wavelength"), std::string::npos) << err;
  p.wavelength = 5e3;
  p.amplitude_chute = 1.0;
  EXPECT_FALSE(p.validate(&err));
  EXPECT_NE(err.find("amplitude_chute"), std::string::npos) << err;
}
