// CSV loaders: round trip and error messages naming file, line and column.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "gnc/models/csv_loaders.hpp"

namespace gm = gnc::models;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
std::string error_of(void (*f)(const std::string&), const std::string& path) {
  try {
    f(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
void load_atm(const std::string& p) { gm::load_atmosphere_csv(p); }
void load_aero(const std::string& p) { gm::load_aero_csv(p); }
}  // namespace

TEST(CsvLoaders, LoadsAtmosphereTableWithAnyColumnOrder) {
  const std::string path = write("atm_ok.csv",
                                 "# test table\n"
                                 "sound_speed_mps, altitude_m, density_kgm3\n"
                                 "230, 0, 0.013\n220, 10000, 0.0058\n"
                                 "200, 30000, 7.5e-4\n185, 50000, 6.4e-5\n\n"
                                 "170, 100000, 7.7e-8\n");
  const gm::AtmosphereTable t = gm::load_atmosphere_csv(path);
  ASSERT_EQ(t.altitudes().size(), 5u);
  EXPECT_NEAR(t.density(10000.0), 0.0058, 1e-15);
  EXPECT_NEAR(t.sound_speed(50000.0), 185.0, 1e-12);
  std::remove(path.c_str());
}

TEST(CsvLoaders, LoadsAeroTable) {
  const std::string path = write("aero_ok.csv", "mach,cd,cl\n1,1.3,0.2\n2,1.5,0.3\n5,1.6,0.32\n10,1.65,0.33\n");
  const gm::AeroTable t = gm::load_aero_csv(path);
  EXPECT_NEAR(t.eval(5.0).cd, 1.6, 1e-15);
  EXPECT_NEAR(t.eval(2.0).cl, 0.3, 1e-15);
  std::remove(path.c_str());
}

TEST(CsvLoaders, BadNumberNamesFileLineAndColumn) {
  const std::string path = write("atm_bad.csv",
                                 "altitude_m,density_kgm3,sound_speed_mps\n"
                                 "0,0.013,230\n1000,0.012x,229\n");
  const std::string e = error_of(load_atm, path);
  EXPECT_NE(e.find(path + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("density_kgm3"), std::string::npos) << e;
  EXPECT_NE(e.find("0.012x"), std::string::npos) << e;
  std::remove(path.c_str());
}

TEST(CsvLoaders, MissingColumnNamesFileLineAndColumn) {
  const std::string path = write("aero_bad.csv", "# comment\nmach,cd\n1,1.3\n");
  const std::string e = error_of(load_aero, path);
  EXPECT_NE(e.find(path + ":2:"), std::string::npos) << e;
  EXPECT_NE(e.find("missing column cl"), std::string::npos) << e;
  std::remove(path.c_str());
}

TEST(CsvLoaders, NonPositiveDensityNamesLine) {
  const std::string p = write("atm_neg.csv", "altitude_m,density_kgm3,sound_speed_mps\n0,1e-2,230\n1,-1e-3,230\n2,1e-3,230\n3,1e-4,230\n");
  const std::string e = error_of(load_atm, p);
  EXPECT_NE(e.find(p + ":3: column density_kgm3: must be > 0 and <= 10, got -1e-3"), std::string::npos) << e;
  std::remove(p.c_str());
}

TEST(CsvLoaders, ShortRowAndBadTableAndMissingFile) {
  const std::string p1 = write("aero_short.csv", "mach,cd,cl\n1,1.3,0.2\n2,1.4\n");
  EXPECT_NE(error_of(load_aero, p1).find(p1 + ":3:"), std::string::npos);
  const std::string p2 = write("aero_order.csv", "mach,cd,cl\n1,1.3,0.2\n3,1.4,0.3\n2,1.5,0.3\n4,1.6,0.3\n");
  const std::string e2 = error_of(load_aero, p2);
  EXPECT_NE(e2.find(p2 + ":4: column mach: must increase strictly, got 2 after 3"), std::string::npos) << e2;
  EXPECT_NE(error_of(load_aero, "/nonexistent/x.csv").find("/nonexistent/x.csv: cannot open"),
            std::string::npos);
  std::remove(p1.c_str());
  std::remove(p2.c_str());
}

TEST(CsvLoaders, TextInMemoryLoadsAsTheFileAndErrorsNameTheGivenName) {
  const std::string text = "mach,cd,cl\n1,1.3,0.2\n2,1.5,0.3\n5,1.6,0.32\n10,1.65,0.33\n";
  const std::string path = write("aero_mem.csv", text);
  const gm::AeroTable file = gm::load_aero_csv(path);
  const gm::AeroTable memory = gm::parse_aero_csv(text, "shown.csv");
  EXPECT_EQ(memory.machs(), file.machs());
  EXPECT_EQ(memory.eval(3.3).cd, file.eval(3.3).cd);
  std::remove(path.c_str());
  try {
    gm::parse_atmosphere_csv("altitude_m,density_kgm3,sound_speed_mps\n0,x,1\n", "shown.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("shown.csv:2: column density_kgm3", 0), 0u) << e.what();
  }
}

// Text without a file (the entry point of the fuzzers): NaN and infinity, values outside the
// column's range, a table with a header only.
TEST(CsvLoaders, EveryValueIsFiniteAndInItsRange) {
  const std::string header = "altitude_m,density_kgm3,sound_speed_mps\n";
  const auto error_in = [](const std::string& text) {
    try {
      gm::parse_atmosphere_csv(text, "atm.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_in(header + "0,1e-2,230\n1,nan,230\n"), "atm.csv:3: column density_kgm3: must be a finite number, got 'nan'");
  EXPECT_EQ(error_in(header + "0,1e-2,inf\n"), "atm.csv:2: column sound_speed_mps: must be a finite number, got 'inf'");
  EXPECT_EQ(error_in(header + "0,1e-2,230\n2e6,1e-3,230\n"),
            "atm.csv:3: column altitude_m: must be >= -10000 and <= 1e+06, got 2e6");
  EXPECT_EQ(error_in(header + "# no rows\n"), "atm.csv: no rows after the header");
  EXPECT_EQ(error_in(""), "atm.csv: empty file (header line required)");
  try {
    gm::parse_aero_csv("mach,cd,cl\n1,1.3,0.2\n2,11,0.2\n", "aero.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "aero.csv:3: column cd: must be > 0 and <= 10, got 11");
  }
  const gm::TableRows w = gm::parse_table_csv("north_mps,altitude_m,east_mps\n1,0,2\n3,100,4\n", "w.csv", gm::TableKind::Wind);
  ASSERT_EQ(w.columns.size(), 3u);
  EXPECT_EQ(w.columns[0], (std::vector<double>{0, 100}));  // in table_columns order
  EXPECT_EQ(w.columns[1], (std::vector<double>{1, 3}));
  EXPECT_EQ(w.lines, (std::vector<long>{2, 3}));
}

TEST(CsvLoaders, ADirectoryIsNoTable) {
  const std::string e = error_of(load_atm, ::testing::TempDir());
  EXPECT_NE(e.find("a directory, not a regular file"), std::string::npos) << e;
}
