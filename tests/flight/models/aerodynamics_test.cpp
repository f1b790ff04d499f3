// Aerodynamic table, perturbations, aero accelerations and path quantities.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/models/aero_accelerations.hpp"
#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/autodiff.hpp"
#include "gnc/models/path_constraints.hpp"

namespace gm = gnc::models;

TEST(Aerodynamics, RepresentativeTableHasCapsuleCharacter) {
  const gm::AeroTable t = gm::AeroTable::representative();
  for (double m : {1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 28.0}) {
    const auto a = t.eval(m);
    EXPECT_NEAR(a.cl / a.cd, 0.2, 0.01) << m;  // L/D about 0.2 (Section 2.3)
  }
  for (double m : {10.0, 20.0, 25.0}) {
    EXPECT_GE(t.eval(m).cd, 1.6);
    EXPECT_LE(t.eval(m).cd, 1.7);
  }
  EXPECT_LT(t.eval(0.8).cd, t.eval(2.0).cd);  // drag rises through the transonic region
  EXPECT_EQ(t.eval(40.0).cd, t.eval(30.0).cd);  // held outside the table
}

TEST(Aerodynamics, DerivativesMatchFiniteDifferences) {
  const gm::AeroTable t = gm::AeroTable::representative();
  gm::AeroPerturbation p;
  p.cd_scale = 1.1;
  p.cd_amplitude = 0.05;
  p.cd_wavelength = 4.0;
  p.cd_phase = 0.3;
  p.cl_scale = 0.9;
  p.cl_amplitude = 0.08;
  p.cl_wavelength = 6.0;
  p.cl_phase = -1.0;
  const gm::PerturbedAero pa(t, p);
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  for (double m : {0.7, 1.13, 2.4, 7.7, 15.2, 26.0}) {
    const double d = 1e-5;
    for (int k = 0; k < 2; ++k) {
      const auto a = k == 0 ? t.eval(m) : pa.eval(m);
      const auto ap = k == 0 ? t.eval(m + d) : pa.eval(m + d);
      const auto am = k == 0 ? t.eval(m - d) : pa.eval(m - d);
      EXPECT_NEAR(a.dcd_dm, (ap.cd - am.cd) / (2 * d), 1e-7) << m;
      EXPECT_NEAR(a.dcl_dm, (ap.cl - am.cl) / (2 * d), 1e-7) << m;
    }
    const auto e = pa.eval(AD(m, 1, 0));
    EXPECT_NEAR(e.cd.derivatives()[0], pa.eval(m).dcd_dm, 1e-12);
    // Perturbation formula: scale * C * (1 + A sin(2 pi M / wavelength + phase)).
    EXPECT_NEAR(pa.eval(m).cd, 1.1 * t.eval(m).cd * (1 + 0.05 * std::sin(2 * gm::kPi * m / 4.0 + 0.3)), 1e-14);
    EXPECT_NEAR(pa.eval(m).cl, 0.9 * t.eval(m).cl * (1 + 0.08 * std::sin(2 * gm::kPi * m / 6.0 - 1.0)), 1e-14);
  }
}

TEST(Aerodynamics, FitRejectsBadRows) {
  gm::AeroTable t;
  std::string err;
  EXPECT_FALSE(t.fit({1, 2, 3, 4}, {1.5, 1.5, 0.0, 1.5}, {0.3, 0.3, 0.3, 0.3}, &err));
  EXPECT_NE(err.find("row 2"), std::string::npos) << err;
  EXPECT_FALSE(t.fit({1, 2, 2, 4}, {1.5, 1.5, 1.5, 1.5}, {0.3, 0.3, 0.3, 0.3}, &err));
  EXPECT_NE(err.find("point 2"), std::string::npos) << err;
}

TEST(PathConstraints, FormulasByHand) {
  // (2.2): q = 0.5 * 0.01 * 4000^2 = 80 kPa; D = q S CD / m.
  const auto a = gm::aero_accelerations(0.01, 4000.0, 1.6, 0.32, 1050.0, 6.1575);
  EXPECT_NEAR(a.drag, 80000.0 * 6.1575 * 1.6 / 1050.0, 1e-9);
  EXPECT_NEAR(a.lift / a.drag, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(gm::dynamic_pressure(0.01, 4000.0), 80000.0);  // (2.27)
  // (2.26): 1.9027e-4 * sqrt(0.01/0.7) * 4000^3
  EXPECT_NEAR(gm::heat_flux(0.01, 4000.0, 0.7), 1.9027e-4 * std::sqrt(0.01 / 0.7) * 6.4e10, 1e-3);
  EXPECT_NEAR(gm::load_factor(30.0, 40.0), 50.0 / 9.80665, 1e-14);  // (2.28)
}

TEST(Aerodynamics, PerturbationValidateNamesTheBadField) {
  gm::AeroPerturbation p;
  std::string err;
  EXPECT_TRUE(p.validate(&err));
  p.cl_scale = 0.0;
  EXPECT_FALSE(p.validate(&err));
  EXPECT_NE(err.find("cl_scale"), std::string::npos) << err;
  p.cl_scale = 1.0;
  p.cd_wavelength = -1.0;
  EXPECT_FALSE(p.validate(&err));
  EXPECT_NE(err.find("cd_wavelength"), std::string::npos) << err;
}
