#include "gnc/campaign/campaign_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "gnc/campaign/campaign_summary.hpp"
#include "gnc/campaign/ellipse.hpp"
#include "gnc/plot/plot.hpp"

namespace gnc::campaign {

namespace {

namespace fs = std::filesystem;
using plot::Figure;
using plot::Panel;
using plot::Series;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<const CaseRow*> completed(const std::vector<CaseRow>& rows, const std::string& mode) {
  std::vector<const CaseRow*> out;
  for (const CaseRow& r : rows)
    if (r.mode == mode && r.completed) out.push_back(&r);
  return out;
}

// A horizontal line at y from x0 to x1.
Series level(double y, double x0, double x1, std::string label) {
  Series s{std::move(label), {x0, x1}, {y, y}};
  return s;
}

// The terminal velocity directions: from each terminal point (crossrange, downrange) a segment of
// length len along (sin course, cos course); segments separated by NaN breaks.
Series direction_series(const std::vector<const CaseRow*>& rs, double len) {
  Series dirs{"terminal velocity direction", {}, {}, "lines"};
  for (const CaseRow* r : rs) {
    const double x = r->miss.crossrange_km, y = r->miss.downrange_km;
    dirs.x.insert(dirs.x.end(), {x, x + len * std::sin(r->terminal_course_deg * kDeg), kNan});
    dirs.y.insert(dirs.y.end(), {y, y + len * std::cos(r->terminal_course_deg * kDeg), kNan});
  }
  return dirs;
}

// Points (x, y), their mean and 1/2/3 sigma ellipses into p (ellipses need 3 points or more).
void ellipse_series(const std::vector<double>& x, const std::vector<double>& y, Panel& p) {
  p.series.push_back({"cases", x, y, "points"});
  if (x.size() < 3) return;
  const Ellipse e = sigma_ellipse(x, y);
  for (int k = 1; k <= 3; ++k) {
    Series s{std::to_string(k) + " sigma", {}, {}, "lines"};
    ellipse_outline(e, k, 181, s.x, s.y);
    p.series.push_back(std::move(s));
  }
  p.series.push_back({"mean", {e.cx}, {e.cy}, "points"});
}

fs::path figure(const fs::path& dir, const std::string& name, const Figure& f) {
  const fs::path png = dir / name;
  plot::write_png(f, png);
  return png;
}

fs::path footprint_png(const fs::path& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes) {
  Figure f;
  f.title = "Dispersion at parachute opening (cf. thesis Figure 6.16)";
  f.columns = static_cast<int>(modes.size());
  f.width_px = 600 * f.columns;
  f.height_px = 640;
  for (const std::string& m : modes) {
    const std::vector<const CaseRow*> rs = completed(rows, m);
    double extent = 15.0;
    for (const CaseRow* r : rs) extent = std::max(extent, r->miss.horizontal_km);
    Panel p{m + " (" + std::to_string(rs.size()) + " cases)", "crossrange [km] (> 0 right)",
            "downrange [km] (> 0 overshoot)", {}, true};
    for (double radius : {5.0, 10.0, 15.0}) p.series.push_back(plot::circle(0, 0, radius, std::to_string(int(radius)) + " km"));
    Series pts{"terminal points", {}, {}, "points"};
    for (const CaseRow* r : rs) {
      pts.x.push_back(r->miss.crossrange_km);
      pts.y.push_back(r->miss.downrange_km);
    }
    p.series.push_back(std::move(pts));
    p.series.push_back(direction_series(rs, 0.04 * extent));
    f.panels.push_back(std::move(p));
  }
  return figure(dir, "footprint.png", f);
}

fs::path ellipses_png(const fs::path& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes) {
  Figure f;
  f.title = "Sigma ellipses at parachute opening (cf. thesis Figures 6.17, 6.18)";
  f.columns = static_cast<int>(modes.size());
  f.width_px = 600 * f.columns;
  f.height_px = 1100;
  std::vector<Panel> top, side;
  for (const std::string& m : modes) {
    const std::vector<const CaseRow*> rs = completed(rows, m);
    std::vector<double> cross, down, alt;
    double extent = 1.0;
    for (const CaseRow* r : rs) {
      cross.push_back(r->miss.crossrange_km);
      down.push_back(r->miss.downrange_km);
      alt.push_back(r->miss.altitude_km);
      extent = std::max(extent, r->miss.horizontal_km);
    }
    Panel t{m + ": top down", "crossrange [km]", "downrange [km]", {}, true};
    ellipse_series(cross, down, t);
    t.series.push_back(direction_series(rs, 0.04 * extent));
    top.push_back(std::move(t));
    Panel s{m + ": side", "downrange [km]", "altitude error [km]", {}};
    ellipse_series(down, alt, s);
    side.push_back(std::move(s));
  }
  for (Panel& p : top) f.panels.push_back(std::move(p));
  for (Panel& p : side) f.panels.push_back(std::move(p));
  return figure(dir, "ellipses.png", f);
}

fs::path miss_cdf_png(const fs::path& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes) {
  Figure f;
  f.title = "Horizontal miss at parachute opening";
  f.width_px = 900;
  f.height_px = 600;
  Panel p{"empirical distribution", "horizontal miss [km]", "fraction of cases below", {}};
  for (const std::string& m : modes) {
    std::vector<double> miss;
    for (const CaseRow* r : completed(rows, m)) miss.push_back(r->miss.horizontal_km);
    std::sort(miss.begin(), miss.end());
    Series s{m, {}, {}, "lines"};
    for (size_t i = 0; i < miss.size(); ++i) {
      s.x.push_back(miss[i]);
      s.y.push_back(static_cast<double>(i + 1) / static_cast<double>(miss.size()));
    }
    p.series.push_back(std::move(s));
  }
  p.series.push_back({"95 %", {0.0, 0.0}, {0.95, 0.95}, "lines"});
  double top = 15.0;
  for (const Series& s : p.series)
    if (!s.x.empty()) top = std::max(top, s.x.back());
  p.series.back().x[1] = top;
  f.panels.push_back(std::move(p));
  return figure(dir, "miss_cdf.png", f);
}

fs::path peaks_png(const fs::path& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes) {
  struct Q {
    const char* title;
    const char* ylabel;
    double limit;
    double (*get)(const CaseRow&);
  };
  const Q qs[] = {
      {"peak heat flux", "kW/m^2", kHeatFluxLimitKwM2, [](const CaseRow& r) { return r.peaks.heat_flux_kw_m2; }},
      {"peak dynamic pressure", "kPa", kDynamicPressureLimitKpa,
       [](const CaseRow& r) { return r.peaks.dynamic_pressure_kpa; }},
      {"peak load factor", "g", kLoadFactorLimitG, [](const CaseRow& r) { return r.peaks.load_factor_g; }},
      {"dynamic pressure at parachute opening", "Pa", 0.0, [](const CaseRow& r) { return r.chute_q_pa; }}};
  double chute_limit = 0.0;
  for (const CaseRow& r : rows) chute_limit = std::max(chute_limit, r.chute_q_limit_pa);
  Figure f;
  f.title = "Path constraints per case (limits: Table 6.2; parachute limit, thesis 550 Pa)";
  f.columns = 2;
  f.width_px = 1400;
  f.height_px = 1000;
  double last_case = 1.0;
  for (const CaseRow& r : rows) last_case = std::max(last_case, static_cast<double>(r.index));
  for (const Q& q : qs) {
    Panel p{q.title, "case", q.ylabel, {}};
    for (const std::string& m : modes) {
      Series s{m, {}, {}, "points"};
      for (const CaseRow* r : completed(rows, m)) {
        s.x.push_back(static_cast<double>(r->index));
        s.y.push_back(q.get(*r));
      }
      p.series.push_back(std::move(s));
    }
    if (q.limit > 0.0) {
      p.series.push_back(level(q.limit, 0.0, last_case, "limit"));
    } else {
      p.series.push_back(level(chute_limit, 0.0, last_case, "parachute limit"));
      p.series.push_back(level(kThesisChuteDynamicPressurePa, 0.0, last_case, "thesis 550 Pa"));
    }
    f.panels.push_back(std::move(p));
  }
  return figure(dir, "peaks.png", f);
}

// Each mode's miss against the oracle's, case by case, with the line of equal miss: how far each
// case is from what no guidance can beat (docs/montecarlo.md, "Oracle").
fs::path oracle_png(const fs::path& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes) {
  std::map<uint64_t, double> oracle;
  for (const CaseRow* r : completed(rows, kOracleMode)) oracle[r->index] = r->miss.horizontal_km;
  Figure f;
  f.title = "Horizontal miss against the oracle's, paired by case";
  f.columns = std::max<int>(1, static_cast<int>(modes.size()) - 1);
  f.width_px = 600 * f.columns;
  f.height_px = 640;
  for (const std::string& m : modes) {
    if (m == kOracleMode) continue;
    Panel p{m, "oracle miss [km]", m + " miss [km]", {}, true};
    Series pts{"cases", {}, {}, "points"};
    double top = 1.0;
    for (const CaseRow* r : completed(rows, m)) {
      const auto it = oracle.find(r->index);
      if (it == oracle.end()) continue;
      pts.x.push_back(it->second);
      pts.y.push_back(r->miss.horizontal_km);
      top = std::max({top, it->second, r->miss.horizontal_km});
    }
    p.series.push_back(std::move(pts));
    p.series.push_back({"equal miss", {0.0, top}, {0.0, top}, "lines"});
    f.panels.push_back(std::move(p));
  }
  return figure(dir, "miss_vs_oracle.png", f);
}

// One panel of column c (scaled) against time (or against column xc) for every history of mode m.
Panel history_panel(const std::vector<History>& hs, const std::string& m, int c, double scale, std::string title,
                    std::string ylabel, int xc = kTime, std::string xlabel = "time [s]") {
  Panel p{std::move(title), std::move(xlabel), std::move(ylabel), {}};
  for (const History& h : hs) {
    if (h.mode != m) continue;
    Series s;
    s.x = h.columns[xc];
    s.y = h.columns[c];
    for (double& v : s.y) v *= scale;
    p.series.push_back(std::move(s));
  }
  return p;
}

}  // namespace

std::vector<fs::path> write_campaign_plots(const fs::path& dir, const std::vector<CaseRow>& rows,
                                           const std::vector<std::string>& modes, const std::vector<History>& histories) {
  fs::create_directories(dir);
  std::vector<fs::path> out = {footprint_png(dir, rows, modes), ellipses_png(dir, rows, modes),
                               miss_cdf_png(dir, rows, modes), peaks_png(dir, rows, modes)};
  if (std::find(modes.begin(), modes.end(), kOracleMode) != modes.end() && modes.size() > 1)
    out.push_back(oracle_png(dir, rows, modes));
  for (const std::string& m : modes) {
    if (std::none_of(histories.begin(), histories.end(), [&m](const History& h) { return h.mode == m; })) continue;
    Figure s;
    s.title = "State histories, " + m + " (cf. thesis Figure 6.19)";
    s.columns = 4;
    s.width_px = 1800;
    s.height_px = 900;
    s.panels = {history_panel(histories, m, kAltitude, 1e-3, "altitude", "km"),
                history_panel(histories, m, kLongitude, 1.0, "longitude", "deg"),
                history_panel(histories, m, kLatitude, 1.0, "latitude", "deg"),
                history_panel(histories, m, kVelocity, 1.0, "velocity", "m/s"),
                history_panel(histories, m, kFlightPath, 1.0, "flight-path angle", "deg"),
                history_panel(histories, m, kHeading, 1.0, "heading", "deg"),
                history_panel(histories, m, kBank, 1.0, "bank angle", "deg"),
                history_panel(histories, m, kLatitude, 1.0, "ground track", "latitude [deg]", kLongitude,
                              "longitude [deg]")};
    out.push_back(figure(dir, "states_" + m + ".png", s));
    Figure c;
    c.title = "Path constraints, " + m + " (cf. thesis Figure 6.20; limits Table 6.2)";
    c.columns = 3;
    c.width_px = 1800;
    c.height_px = 600;
    c.panels = {history_panel(histories, m, kHeatFlux, 1.0, "heat flux", "kW/m^2"),
                history_panel(histories, m, kDynamicPressure, 1e-3, "dynamic pressure", "kPa"),
                history_panel(histories, m, kLoadFactor, 1.0, "load factor", "g")};
    double t_end = 1.0;
    for (const History& h : histories)
      if (h.mode == m && h.size()) t_end = std::max(t_end, h.columns[kTime].back());
    const double limits[] = {kHeatFluxLimitKwM2, kDynamicPressureLimitKpa, kLoadFactorLimitG};
    for (int i = 0; i < 3; ++i) c.panels[i].series.push_back(level(limits[i], 0.0, t_end, "limit"));
    out.push_back(figure(dir, "path_constraints_" + m + ".png", c));
  }
  return out;
}

}  // namespace gnc::campaign
