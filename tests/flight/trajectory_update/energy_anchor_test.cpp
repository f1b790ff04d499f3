// trajectory_update::anchor_energy (docs/two_dof.md, "Partial steps"): the affine map of the energy
// axis against the closed form E' = E_end + (E - E_end) k, k = (E_start - E_end) / (E_0 - E_end),
// the refusals, and the other samples untouched.
#include <gtest/gtest.h>

#include "gnc/trajectory_update/energy_anchor.hpp"

using gnc::trajectory_update::anchor_energy;

namespace {

gnc::msg::ReferenceTrajectory reference() {
  gnc::msg::ReferenceTrajectory r;
  r.energy_jkg = {1.2e7, 9.0e6, 4.0e6, 1.3e5};
  r.drag_mps2 = {0.1, 20.0, 60.0, 5.0};
  r.velocity_mps = {5400.0, 4200.0, 2800.0, 430.0};
  return r;
}

}  // namespace

TEST(EnergyAnchor, MapsTheAxisAffinelyOntoTheEstimatesEnergy) {
  gnc::msg::ReferenceTrajectory r = reference();
  const gnc::msg::ReferenceTrajectory before = r;
  const double start = 1.1e7, end = 1.3e5;
  ASSERT_TRUE(anchor_energy(r, start));
  const double k = (start - end) / (1.2e7 - end);
  EXPECT_EQ(r.energy_jkg.front(), start);
  EXPECT_EQ(r.energy_jkg.back(), end);
  for (std::size_t i = 1; i + 1 < r.energy_jkg.size(); ++i)
    EXPECT_NEAR(r.energy_jkg[i], end + (before.energy_jkg[i] - end) * k, 1e-9 * before.energy_jkg[i]) << i;
  EXPECT_EQ(r.drag_mps2, before.drag_mps2);
  EXPECT_EQ(r.velocity_mps, before.velocity_mps);
}

TEST(EnergyAnchor, RefusesAScaleOutsideItsBoundsAndDegenerateAxes) {
  gnc::msg::ReferenceTrajectory r = reference();
  const gnc::msg::ReferenceTrajectory before = r;
  EXPECT_FALSE(anchor_energy(r, 1.3e5 + 0.4 * (1.2e7 - 1.3e5)));  // k = 0.4
  EXPECT_FALSE(anchor_energy(r, 1.3e5 + 2.1 * (1.2e7 - 1.3e5)));  // k = 2.1
  EXPECT_FALSE(anchor_energy(r, 1.0e5));                          // below the end
  EXPECT_EQ(r.energy_jkg, before.energy_jkg);
  gnc::msg::ReferenceTrajectory flat = reference();
  flat.energy_jkg = {1e6, 1e6, 1e6, 1e6};
  EXPECT_FALSE(anchor_energy(flat, 2e6));
  gnc::msg::ReferenceTrajectory empty;
  EXPECT_FALSE(anchor_energy(empty, 2e6));
  EXPECT_TRUE(anchor_energy(r, 1.3e5 + 2.0 * (1.2e7 - 1.3e5)));  // the bounds themselves are taken
}
