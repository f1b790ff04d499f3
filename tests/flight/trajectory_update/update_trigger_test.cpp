// UpdateTrigger (asynchronous mode, Section 6.4): the position error against the analytic
// great-circle distance, the accumulated drag error against the analytic integral of a constant
// bias, the thresholds, and the start at valid_from_tick and at track().
#include "gnc/trajectory_update/update_trigger.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/constants.hpp"

namespace gnc::trajectory_update {
namespace {

constexpr double kR = models::kMarsRadius;

// A straight reference: energy 1e7 .. 1e6 J/kg, latitude 0, longitude growing 1e-7 rad per J/kg
// flown, drag 10 m/s^2.
msg::ReferenceTrajectory reference() {
  msg::ReferenceTrajectory r;
  r.valid = true;
  r.valid_from_tick = 5;
  for (int i = 0; i <= 90; ++i) {
    const double e = 1e7 - 1e5 * i;
    r.energy_jkg.push_back(e);
    r.drag_mps2.push_back(10.0);
    r.lod_vertical.push_back(0.1);
    r.longitude_rad.push_back(1e-7 * (1e7 - e));
    r.latitude_rad.push_back(0.0);
  }
  return r;
}

msg::NavEstimate nav(uint32_t tick, double energy, double dlat_rad, double drag) {
  msg::NavEstimate n;
  n.tick = tick;
  n.energy_jkg = energy;
  n.longitude_rad = 1e-7 * (1e7 - energy);
  n.latitude_rad = dlat_rad;
  n.drag_mps2 = drag;
  return n;
}

UpdateThresholds thresholds() {
  UpdateThresholds a;
  a.position_error_km = 2.0;
  a.drag_error_fraction = 0.02;
  return a;
}

TEST(UpdateTrigger, OnTheTrajectoryNoUpdateIsNeeded) {
  UpdateTrigger t(thresholds());
  t.track(reference());
  for (uint32_t k = 5; k < 50; ++k) t.observe(nav(k, 1e7 - 1.3e5 * (k - 5), 0.0, 10.0));
  EXPECT_NEAR(t.errors().position_km, 0.0, 1e-9);
  EXPECT_EQ(t.errors().drag_fraction, 0.0);
  EXPECT_FALSE(t.needs_update());
}

TEST(UpdateTrigger, PositionErrorIsTheGreatCircleDistance) {
  UpdateTrigger t(thresholds());
  t.track(reference());
  const double dlat = 1.5e3 / kR;  // 1.5 km north of the trajectory
  t.observe(nav(10, 5.55e6, dlat, 10.0));
  EXPECT_NEAR(t.errors().position_km, 1.5, 1e-9);
  EXPECT_FALSE(t.needs_update());
  t.observe(nav(11, 5.5e6, 2.5e3 / kR, 10.0));
  EXPECT_NEAR(t.errors().position_km, 2.5, 1e-9);
  EXPECT_TRUE(t.needs_update());
}

TEST(UpdateTrigger, DragErrorIsTheRelativeAccumulatedBias) {
  UpdateTrigger t(thresholds());
  t.track(reference());
  // A constant 1.5 % bias: the fraction is exactly 0.015 whatever the energy steps.
  const double energies[] = {9.9e6, 9.7e6, 9.65e6, 9.1e6, 8.0e6};
  uint32_t k = 5;
  for (double e : energies) t.observe(nav(k++, e, 0.0, 10.15));
  EXPECT_NEAR(t.errors().drag_fraction, 0.015, 1e-12);
  EXPECT_FALSE(t.needs_update());
  // Then 5 % too much drag over as much energy again: (0.015 * 1.9e6 + 0.05 * 1.9e6 - the
  // trapezoid of the step) / (10 * 3.8e6).
  t.observe(nav(k++, 8.0e6 - 1e-6, 0.0, 10.5));  // the jump itself, over no energy
  t.observe(nav(k++, 6.1e6, 0.0, 10.5));
  EXPECT_NEAR(t.errors().drag_fraction, (0.15 * 1.9e6 + 0.5 * (1.9e6 - 1e-6)) / (10.0 * (3.8e6 - 1e-6)), 1e-9);
  EXPECT_TRUE(t.needs_update());
  // A new trajectory starts the accumulation anew.
  t.track(reference());
  EXPECT_FALSE(t.needs_update());
  EXPECT_EQ(t.errors().drag_fraction, 0.0);
}

TEST(UpdateTrigger, NothingIsObservedBeforeTheTrajectoryIsValid) {
  UpdateTrigger t(thresholds());
  t.observe(nav(10, 5e6, 1.0, 50.0));  // before any track()
  EXPECT_FALSE(t.needs_update());
  t.track(reference());
  t.observe(nav(4, 5e6, 1.0, 50.0));  // before valid_from_tick 5
  EXPECT_FALSE(t.needs_update());
  t.observe(nav(5, 5e6, 1.0, 10.0));
  EXPECT_TRUE(t.needs_update());  // 1 rad off
}

}  // namespace
}  // namespace gnc::nodes
