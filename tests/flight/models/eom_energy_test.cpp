// Energy-domain equations (2.23-2.25) against the time-domain ones divided by dE/dt.
#include <gtest/gtest.h>

#include <random>

#include "gnc/models/eom_energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;

TEST(EomEnergy, EqualsTimeDomainDividedByEnergyRate) {
  const auto m = gm::test::nominal_model(gm::Planet::guidance());
  std::mt19937_64 rng(11);
  for (int k = 0; k < 100; ++k) {
    const gm::StateVector<double> x = gm::test::random_state(rng);
    const double sigma = gm::test::uniform(rng, -3.0, 3.0);
    const gm::StateVector<double> dt = gm::time_rates(m, x, sigma);
    const auto as = gm::aero_state(m, x, gm::Vector3<double>(gm::Vector3<double>::Zero()));
    const double Edot = -x[gm::kV] * as.drag;  // (2.21)
    const gm::StateVector<double> de = gm::energy_rates(m, x, sigma);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(de[i], dt[i] / Edot, 1e-10 * std::abs(dt[i] / Edot) + 1e-15) << i << " sample " << k;
  }
}
