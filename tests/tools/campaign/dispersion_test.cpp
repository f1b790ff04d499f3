// Dispersion draws stay inside the Table 6.4 bounds, are reproducible from the seed, and are
// applied to the scenario as documented.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/campaign/dispersion.hpp"
#include "gnc/campaign/runner.hpp"
#include "gnc/random/random_source.hpp"

namespace gc = gnc::campaign;

TEST(CampaignDispersion, InsideTable64Bounds) {
  double max_alt = 0, max_wind = 0, min_blend = 0, max_blend = 0;
  for (uint64_t k = 0; k < 2000; ++k) {
    const gc::Dispersion d = gc::draw_dispersion(gc::case_seed(7, k));
    const auto& p = d.perturbations;
    ASSERT_LE(std::fabs(p.altitude_m), 3000.0);
    ASSERT_LE(std::fabs(p.longitude_deg), 0.3265);
    ASSERT_LE(std::fabs(p.latitude_deg), 0.1632);
    ASSERT_LE(std::fabs(p.velocity_mps), 200.0);
    ASSERT_LE(std::fabs(p.flight_path_deg), 1.0);
    ASSERT_LE(std::fabs(p.heading_deg), 1.0);
    ASSERT_LE(std::fabs(p.mass_kg), 20.0);
    ASSERT_LE(std::fabs(d.atmosphere_blend), 1.0);
    ASSERT_GE(d.density_sine.amplitude_entry, 0.0);
    ASSERT_LE(d.density_sine.amplitude_entry, 0.5);
    ASSERT_GE(d.density_sine.amplitude_chute, 0.0);
    ASSERT_LE(d.density_sine.amplitude_chute, 0.1);
    ASSERT_GE(d.density_sine.wavelength_m, 10000.0);
    ASSERT_LE(d.density_sine.wavelength_m, 40000.0);
    for (const auto* m : {&d.cd_sine, &d.cl_sine}) {
      ASSERT_GE(m->amplitude, 0.0);
      ASSERT_LE(m->amplitude, 0.1);
      ASSERT_GE(m->wavelength_mach, 2.0);
      ASSERT_LE(m->wavelength_mach, 20.0);
    }
    const gnc::scenario::WindSine& w = d.wind_sine;
    const double wind = w.amplitude_entry_mps;
    ASSERT_GE(wind, 0.0);
    ASSERT_LE(wind, 200.0);
    ASSERT_GE(w.amplitude_chute_mps, 0.0);
    ASSERT_LE(w.amplitude_chute_mps, 40.0);
    ASSERT_GE(w.wavelength_m, 10000.0);
    ASSERT_LE(w.wavelength_m, 40000.0);
    ASSERT_GE(w.direction_deg, 0.0);
    ASSERT_LT(w.direction_deg, 360.0);
    max_alt = std::max(max_alt, std::fabs(p.altitude_m));
    max_wind = std::max(max_wind, wind);
    min_blend = std::min(min_blend, d.atmosphere_blend);
    max_blend = std::max(max_blend, d.atmosphere_blend);
  }
  // Uniform over the whole range: 2000 draws come close to the ends.
  EXPECT_GT(max_alt, 2950.0);
  EXPECT_GT(max_wind, 195.0);
  EXPECT_LT(min_blend, -0.98);
  EXPECT_GT(max_blend, 0.98);
}

TEST(CampaignDispersion, ReproducibleFromTheSeed) {
  const gc::Dispersion a = gc::draw_dispersion(123456789);
  const gc::Dispersion b = gc::draw_dispersion(123456789);
  const gc::Dispersion c = gc::draw_dispersion(123456790);
  EXPECT_EQ(a.perturbations.altitude_m, b.perturbations.altitude_m);
  EXPECT_EQ(a.wind_sine.direction_deg, b.wind_sine.direction_deg);
  EXPECT_EQ(a.cl_sine.phase_deg, b.cl_sine.phase_deg);
  EXPECT_NE(a.perturbations.altitude_m, c.perturbations.altitude_m);
  // The first draw is the first uniform of the dispersion stream, scaled to +-3000 m.
  gnc::random::RandomSource r(gnc::random::derive_seed(123456789, gc::kDispersionStream));
  EXPECT_EQ(a.perturbations.altitude_m, r.uniform(-3000.0, 3000.0));
  EXPECT_EQ(gc::case_seed(5, 3), gnc::random::derive_seed(5, 3));
}

TEST(CampaignDispersion, AppliedToTheScenario) {
  gnc::scenario::Scenario base;
  base.atmosphere.variant = gnc::scenario::AtmosphereVariant::WarmDusty;
  base.atmosphere.blend = 1.0;
  base.navigation.altitude_noise_m = 10.0;
  const gc::Dispersion d = gc::draw_dispersion(99);
  const gnc::scenario::Scenario s = gc::apply_dispersion(base, d, 99);
  EXPECT_EQ(s.seed, 99u);
  EXPECT_EQ(s.perturbations.velocity_mps, d.perturbations.velocity_mps);
  EXPECT_EQ(s.perturbations.mass_kg, d.perturbations.mass_kg);
  EXPECT_EQ(s.atmosphere.variant, gnc::scenario::AtmosphereVariant::Nominal);
  EXPECT_EQ(s.atmosphere.blend, d.atmosphere_blend);
  EXPECT_EQ(s.atmosphere.density_sine.wavelength_m, d.density_sine.wavelength_m);
  EXPECT_EQ(s.aerodynamics.cd_sine.amplitude, d.cd_sine.amplitude);
  EXPECT_EQ(s.wind.model, gnc::scenario::WindModel::Sine);
  EXPECT_EQ(s.wind.sine.amplitude_entry_mps, d.wind_sine.amplitude_entry_mps);
  EXPECT_EQ(s.wind.sine.direction_deg, d.wind_sine.direction_deg);
  EXPECT_EQ(s.navigation.altitude_noise_m, 10.0);  // the base's noise settings are kept
}

TEST(CampaignDispersion, Shards) {
  EXPECT_EQ(gc::shard_cases(7, 1, 3), (std::vector<uint64_t>{1, 4}));
  EXPECT_EQ(gc::shard_cases(4, 0, 1), (std::vector<uint64_t>{0, 1, 2, 3}));
  EXPECT_THROW(gc::shard_cases(4, 2, 2), std::invalid_argument);
}
