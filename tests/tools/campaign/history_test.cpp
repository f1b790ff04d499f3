// State histories: 1 Hz decimation of a 10 Hz trajectory.csv, the terminal values, and the
// histories.csv round trip and its errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "gnc/campaign/history.hpp"

namespace gc = gnc::campaign;

namespace {
// A trajectory.csv with the history columns among others, rows at 10 Hz from t = 0 to 5.3 s; each
// column c holds c + time (heading: 90 + time).
std::string trajectory() {
  std::string s = "tick,time_s,altitude_m,longitude_deg,latitude_deg,velocity_mps,flight_path_deg,heading_deg,"
                  "bank_cmd_deg,bank_deg,heat_flux_kw_m2,dynamic_pressure_pa,load_factor_g,mach\n";
  char buf[400];
  for (int i = 0; i <= 53; ++i) {
    const double t = 0.1 * i;
    std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,0,%.17g,%.17g,%.17g,%.17g,7\n", i, t,
                  1 + t, 2 + t, 3 + t, 4 + t, 5 + t, 90 + t, 7 + t, 8 + t, 9 + t, 10 + t);
    s += buf;
  }
  return s;
}
}  // namespace

TEST(History, DecimatesToOneHertzPlusTheLastRow) {
  const gc::History h = gc::decimate_trajectory(trajectory(), 1.0);
  ASSERT_EQ(h.size(), 7u);  // 0 1 2 3 4 5 and the last row 5.3
  const double expect[] = {0, 1, 2, 3, 4, 5, 5.3};
  for (size_t i = 0; i < h.size(); ++i) {
    EXPECT_NEAR(h.columns[gc::kTime][i], expect[i], 1e-12);
    EXPECT_NEAR(h.columns[gc::kAltitude][i], 1 + expect[i], 1e-12);
    EXPECT_NEAR(h.columns[gc::kHeading][i], 90 + expect[i], 1e-12);
    EXPECT_NEAR(h.columns[gc::kLoadFactor][i], 10 + expect[i], 1e-12);
  }
  EXPECT_DOUBLE_EQ(gc::terminal_value(trajectory(), "heading_deg"), 90 + 5.3);
  EXPECT_EQ(gc::terminal_value(trajectory(), "mach"), 7.0);
  EXPECT_EQ(gc::decimate_trajectory(trajectory(), 0.1).size(), 54u);  // every row
}

TEST(History, MissingColumnOrBadNumberIsNamed) {
  try {
    gc::terminal_value(trajectory(), "density_kgm3");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("density_kgm3"), std::string::npos) << e.what();
  }
  try {
    gc::decimate_trajectory("time_s,altitude_m\n0,1\n", 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("longitude_deg"), std::string::npos) << e.what();
  }
  std::string bad = trajectory();
  bad.replace(bad.find("\n3,") + 3, 3, "x.x");
  try {
    gc::decimate_trajectory(bad, 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory.csv:5"), std::string::npos) << e.what();
  }
}

TEST(History, CsvRoundTrip) {
  gc::History a = gc::decimate_trajectory(trajectory(), 1.0);
  a.index = 3;
  a.mode = "two_dof";
  gc::History b = gc::decimate_trajectory(trajectory(), 2.0);
  b.index = 3;
  b.mode = "open_loop";
  const std::string text = gc::histories_csv({a, b});
  const std::vector<gc::History> back = gc::parse_histories_csv(text, "histories.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].mode, "two_dof");
  EXPECT_EQ(back[1].mode, "open_loop");
  EXPECT_EQ(back[1].index, 3u);
  ASSERT_EQ(back[1].size(), b.size());
  for (int c = 0; c < gc::kHistoryColumns; ++c)
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(back[0].columns[c][i], a.columns[c][i], 1e-9);
  EXPECT_EQ(gc::histories_csv(back), text);
  try {
    gc::parse_histories_csv(text + "4,two_dof,1,2\n", "h.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("h.csv:" + std::to_string(a.size() + b.size() + 2)), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(gc::parse_histories_csv("case,mode\n", "h.csv"), std::invalid_argument);
}
