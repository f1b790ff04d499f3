// The wind profiles against their definitions, computed here independently: the sinusoid of the
// Monte Carlo campaign (thesis Section 6.5.1, Figure 6.15) and the table.
#include "gnc/sim/wind_profile.hpp"

#include "gnc/sim/environment_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

constexpr double kPi = 3.14159265358979323846;

gnc::sim::WindSineProfile campaign_like() {
  gnc::sim::WindSineProfile p;
  p.amplitude_entry_mps = 180.0;
  p.amplitude_chute_mps = 30.0;
  p.altitude_entry_m = 120e3;
  p.altitude_chute_m = 10e3;
  p.wavelength_m = 17e3;
  p.phase_rad = 0.7;
  p.direction_rad = 2.0;  // towards south-east-ish: north component negative, east positive
  return p;
}

// Speed along the direction: amplitude linear from 30 m/s at 10 km to 180 m/s at 120 km.
double expected_speed(double h) {
  const double hc = std::min(std::max(h, 10e3), 120e3);
  const double a = 30.0 + (hc - 10e3) / 110e3 * 150.0;
  return a * std::sin(2.0 * kPi * h / 17e3 + 0.7);
}

TEST(WindProfile, SineFollowsItsDefinitionAtEveryAltitude) {
  const gnc::sim::WindProfile w = gnc::sim::WindProfile::sine(campaign_like());
  EXPECT_FALSE(w.calm());
  for (double h : {0.0, 5e3, 10e3, 10.5e3, 33.3e3, 65e3, 119e3, 120e3, 130e3}) {
    const auto v = w.at(h);
    const double s = expected_speed(h);
    EXPECT_NEAR(v[0], s * std::cos(2.0), 1e-9) << h;
    EXPECT_NEAR(v[1], s * std::sin(2.0), 1e-9) << h;
    EXPECT_EQ(v[2], 0.0);
  }
}

TEST(WindProfile, SineAmplitudeIsTheEnvelope) {
  // Over one wavelength around each anchor the largest speed is the anchor's amplitude.
  const gnc::sim::WindProfile w = gnc::sim::WindProfile::sine(campaign_like());
  double top = 0.0, bottom = 0.0;
  for (double h = 0.0; h <= 10e3; h += 10.0) bottom = std::max(bottom, std::hypot(w.at(h)[0], w.at(h)[1]));
  for (double h = 120e3; h <= 140e3; h += 10.0) top = std::max(top, std::hypot(w.at(h)[0], w.at(h)[1]));
  EXPECT_NEAR(bottom, 30.0, 0.01);
  EXPECT_NEAR(top, 180.0, 0.01);
  gnc::sim::WindSineProfile bad = campaign_like();
  bad.wavelength_m = 0.0;
  EXPECT_THROW(gnc::sim::WindProfile::sine(bad), std::invalid_argument);
}

TEST(WindProfile, TableInterpolatesAndHolds) {
  const gnc::sim::WindProfile w({{1000.0, 10.0, -4.0}, {3000.0, 30.0, 0.0}});
  EXPECT_EQ(w.at(0.0)[0], 10.0);
  EXPECT_EQ(w.at(2500.0)[0], 25.0);
  EXPECT_EQ(w.at(2500.0)[1], -1.0);
  EXPECT_EQ(w.at(9000.0)[1], 0.0);
  EXPECT_TRUE(gnc::sim::WindProfile().calm());
  EXPECT_EQ(gnc::sim::WindProfile::constant(3.0, 4.0).at(50e3)[1], 4.0);
}

TEST(WindProfile, CsvTextInMemoryAndErrorsNamingTheGivenName) {
  const gnc::sim::WindProfile w =
      gnc::sim::WindProfile::parse_csv("# wind\neast_mps, altitude_m, north_mps\n-4, 1000, 10\n0, 3000, 30\n", "w.csv");
  EXPECT_EQ(w.at(2500.0)[0], 25.0);
  EXPECT_EQ(w.at(2500.0)[1], -1.0);
  try {
    gnc::sim::WindProfile::parse_csv("altitude_m,north_mps,east_mps\n0,0,0\n0,1,1\n", "shown.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "shown.csv:3: column altitude_m: must increase strictly, got 0 after 0");
  }
}

// A NaN altitude (a diverged state) gets the first row, also from a one-row table, whose
// interpolation used to read past its end (found by the wind CSV fuzz harness).
TEST(WindProfile, NanAltitudeGivesTheFirstRow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const gnc::sim::WindProfile one({{1000.0, 10.0, -4.0}});
  EXPECT_EQ(one.at(nan)[0], 10.0);
  EXPECT_EQ(one.at(nan)[1], -4.0);
  const gnc::sim::WindProfile two({{1000.0, 10.0, -4.0}, {3000.0, 30.0, 0.0}});
  EXPECT_EQ(two.at(nan)[0], 10.0);
}

// wind.model: sine in a scenario: anchored at entry.altitude_m and target.altitude_m, angles in deg.
TEST(WindProfile, ScenarioSineIsAnchoredAtEntryAndTarget) {
  gnc::scenario::Scenario s;
  s.entry.altitude_m = 120e3;
  s.target.altitude_m = 10e3;
  s.wind.model = gnc::scenario::WindModel::Sine;
  s.wind.sine = {180.0, 30.0, 17e3, 0.7 * 180.0 / kPi, 2.0 * 180.0 / kPi};
  const gnc::sim::WindProfile w = gnc::sim::make_wind(s);
  for (double h : {8e3, 10e3, 47e3, 120e3}) {
    EXPECT_NEAR(w.at(h)[0], expected_speed(h) * std::cos(2.0), 1e-9) << h;
    EXPECT_NEAR(w.at(h)[1], expected_speed(h) * std::sin(2.0), 1e-9) << h;
  }
}

}  // namespace
