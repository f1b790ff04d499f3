// Gravity (2.7) and the J2 zonal term against an independent computation.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/gravity.hpp"

namespace gm = gnc::models;

TEST(Gravity, SurfaceGravityIs372) {
  const gm::Planet p = gm::Planet::guidance();
  EXPECT_NEAR(gm::central_gravity(p, 0.0), 3.72, 0.005);  // Section 2.4: 3.72 m/s^2
  const gm::Gravity<double> g = gm::gravity(p, p.radius, 0.3);
  EXPECT_DOUBLE_EQ(g.down, p.mu / (p.radius * p.radius));
  EXPECT_EQ(g.north, 0.0);
}

// J2 potential U(r, phi) = mu/r (1 - J2 (R/r)^2 (3 sin^2 phi - 1)/2); g = grad U. Finite
// differences of U give the radial and north components independently of gravity().
TEST(Gravity, J2MatchesFiniteDifferenceOfPotential) {
  const gm::Planet p = gm::Planet::simulation();
  const auto U = [&](double r, double phi) {
    const double s = std::sin(phi);
    return p.mu / r * (1.0 - p.j2 * (p.radius / r) * (p.radius / r) * (3.0 * s * s - 1.0) / 2.0);
  };
  for (double h : {0.0, 50e3, 130e3}) {
    for (double phi : {-1.2, -0.4, 0.0, 0.25, 0.7, 1.4}) {
      const double r = p.radius + h;
      const double dr = 1.0, dphi = 1e-6;
      const double dU_dr = (U(r + dr, phi) - U(r - dr, phi)) / (2.0 * dr);
      const double dU_dphi = (U(r, phi + dphi) - U(r, phi - dphi)) / (2.0 * dphi);
      const gm::Gravity<double> g = gm::gravity(p, r, phi);
      EXPECT_NEAR(g.down, -dU_dr, 1e-8) << "h=" << h << " phi=" << phi;
      EXPECT_NEAR(g.north, dU_dphi / r, 1e-8) << "h=" << h << " phi=" << phi;
    }
  }
  // J2 is a small correction: about 0.3 % of the central term.
  const gm::Gravity<double> g = gm::gravity(p, p.radius, 0.0);
  EXPECT_NEAR(g.down / (p.mu / (p.radius * p.radius)) - 1.0, 1.5 * p.j2, 1e-12);
}
