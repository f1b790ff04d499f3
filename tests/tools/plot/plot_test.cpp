#include "gnc/plot/plot.hpp"

#include "gnuplot_script.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using gnc::plot::Figure;
using gnc::plot::Panel;
using gnc::plot::Series;

std::vector<std::uint8_t> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 | b[at + 3];
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "gnc_plot_test";
  fs::create_directories(dir);  // left for inspection in the temp folder
  return dir / name;
}

Figure two_panels() {
  Figure f;
  f.title = "test \"quotes\" and \\ backslash_underscore";
  f.columns = 2;
  f.width_px = 640;
  f.height_px = 360;
  Panel a{"sine", "x", "sin x", {}, false, false};
  Series s{"sin", {}, {}, "lines"};
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(i * 0.1);
    s.y.push_back(i == 50 ? NAN : std::sin(i * 0.1));  // a gap
  }
  a.series.push_back(s);
  Panel b{"circle", "east", "north", {gnc::plot::circle(0, 0, 5, "5 km")}, true, false};
  Panel c{"empty", "x", "y", {Series{"none", {}, {}, "points"}}, false, true};
  f.panels = {a, b, c};
  return f;
}

TEST(Plot, WritesAPngOfTheRequestedSize) {
  const fs::path png = scratch("two.png");
  gnc::plot::write_png(two_panels(), png);
  const std::vector<std::uint8_t> b = bytes_of(png);
  ASSERT_GT(b.size(), 5000u);  // a drawn figure, not an empty frame
  const std::vector<std::uint8_t> magic{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), b.begin()));
  EXPECT_EQ(be32(b, 16), 640u);  // IHDR width and height
  EXPECT_EQ(be32(b, 20), 360u);
  EXPECT_FALSE(fs::exists(png.string() + ".tmp"));
  EXPECT_FALSE(fs::exists(png.string() + ".gp.tmp"));
}

TEST(Plot, CircleHasItsRadiusAndCloses) {
  const Series c = gnc::plot::circle(1.0, -2.0, 3.0, "r", 37);
  ASSERT_EQ(c.x.size(), 37u);
  for (std::size_t i = 0; i < c.x.size(); ++i)
    EXPECT_NEAR(std::hypot(c.x[i] - 1.0, c.y[i] + 2.0), 3.0, 1e-12);
  EXPECT_NEAR(c.x.front(), c.x.back(), 1e-12);
  EXPECT_NEAR(c.y.front(), c.y.back(), 1e-12);
}

TEST(Plot, MalformedSeriesIsRefusedNamingTheFileAndSeries) {
  Figure f = two_panels();
  f.panels[0].series[0].y.pop_back();
  const fs::path png = scratch("bad.png");
  try {
    gnc::plot::write_png(f, png);
    FAIL() << "no error";
  } catch (const gnc::plot::PlotError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(png.string()), std::string::npos) << m;
    EXPECT_NE(m.find("series 0 (sin)"), std::string::npos) << m;
  }
  f = two_panels();
  f.panels[1].series[0].style = "bogus";
  EXPECT_THROW(gnc::plot::write_png(f, png), gnc::plot::PlotError);
  EXPECT_FALSE(fs::exists(png));
}

TEST(Plot, UnwritableDirectoryIsReported) {
  EXPECT_THROW(gnc::plot::write_png(two_panels(), "/nonexistent-dir/x.png"), gnc::plot::PlotError);
}

TEST(Plot, MissingGnuplotNamesThePackage) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  try {
    gnc::plot::write_png(two_panels(), scratch("x.png"));
    ::setenv("PATH", saved.c_str(), 1);
    FAIL() << "no error";
  } catch (const gnc::plot::PlotError& e) {
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_NE(std::string(e.what()).find("apt-get install gnuplot-nox"), std::string::npos) << e.what();
  }
}

// Equal axes: a square panel with x and y ranges of one length, centred on the data (a footprint
// 200 km tall and 20 km wide gets +-105 km on both axes, not a sliver).
TEST(Plot, EqualAxesPanelIsSquareAroundTheData) {
  Figure f;
  f.title = "footprint";
  Panel p{"tall", "x", "y", {}, true, false};
  p.series.push_back({"points", {-10.0, 10.0, NAN}, {-150.0, 50.0, 7.0}, "points"});
  f.panels.push_back(p);
  const std::string script = gnc::plot::gnuplot_script(f, "x.png");
  EXPECT_NE(script.find("set size square\nset xrange [-105:105]\nset yrange [-155:55]\n"), std::string::npos)
      << script;
  EXPECT_EQ(script.find("ratio -1"), std::string::npos);
}

}  // namespace
