// Campaign figures from hand-made rows and histories: every PNG is written, starts with the PNG
// signature and is not trivially small; a mode without completed runs still gets its panels.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "gnc/campaign/campaign_plots.hpp"

namespace fs = std::filesystem;
namespace gc = gnc::campaign;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

gc::CaseRow row(uint64_t k, const std::string& mode, double down, double cross) {
  gc::CaseRow r;
  r.index = k;
  r.mode = mode;
  r.completed = true;
  r.miss.downrange_km = down;
  r.miss.crossrange_km = cross;
  r.miss.horizontal_km = std::hypot(down, cross);
  r.miss.altitude_km = 0.1 * down;
  r.terminal_course_deg = 10.0 * static_cast<double>(k);
  r.chute_q_pa = 500 + k;
  r.peaks = {1000.0 + k, 10.0 + 0.1 * k, 8.0 + 0.1 * k};
  return r;
}

gc::History history(uint64_t k, const std::string& mode) {
  gc::History h;
  h.index = k;
  h.mode = mode;
  for (int i = 0; i < 50; ++i)
    for (int c = 0; c < gc::kHistoryColumns; ++c) h.columns[c].push_back(c == gc::kTime ? i : c * 10.0 + k + std::sin(0.1 * i));
  return h;
}
}  // namespace

TEST(CampaignPlots, WritesValidPngs) {
  std::vector<gc::CaseRow> rows;
  std::vector<gc::History> hs;
  for (uint64_t k = 0; k < 12; ++k) {
    rows.push_back(row(k, "a", std::sin(k) * 4.0, std::cos(1.3 * k)));
    rows.push_back(row(k, "b", std::sin(k) * 9.0, std::cos(1.3 * k) * 3.0));
    rows.push_back(row(k, "c", 0.0, 0.0));
    rows.back().completed = false;
    if (k < 3) {
      hs.push_back(history(k, "a"));
      hs.push_back(history(k, "b"));
    }
  }
  const fs::path dir = fs::temp_directory_path() / ("gnc_campaign_plots_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::vector<fs::path> pngs = gc::write_campaign_plots(dir, rows, {"a", "b", "c"}, hs);
  const std::vector<std::string> expected = {"footprint.png", "ellipses.png", "miss_cdf.png", "peaks.png",
                                             "states_a.png", "path_constraints_a.png", "states_b.png",
                                             "path_constraints_b.png"};
  ASSERT_EQ(pngs.size(), expected.size());
  for (size_t i = 0; i < pngs.size(); ++i) {
    EXPECT_EQ(pngs[i], dir / expected[i]);
    const std::string png = slurp(pngs[i]);
    EXPECT_GT(png.size(), 10000u) << pngs[i];
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << pngs[i];
  }
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".png") << e.path();
  fs::remove_all(dir);
}
