#include "gnuplot_script.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gnc::plot {
namespace {

// A gnuplot double-quoted string literal (noenhanced text: only \ and " need escaping).
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') q += '\\';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

const std::set<std::string>& styles() {
  static const std::set<std::string> s{"lines", "points", "linespoints", "dots", "boxes", "impulses"};
  return s;
}

void check(const Panel& p, std::size_t pi) {
  for (std::size_t si = 0; si < p.series.size(); ++si) {
    const Series& s = p.series[si];
    const std::string at = "panel " + std::to_string(pi) + " (" + p.title + "), series " +
                           std::to_string(si) + " (" + s.label + "): ";
    if (s.x.size() != s.y.size())
      throw std::invalid_argument(at + std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    if (!styles().count(s.style)) throw std::invalid_argument(at + "unknown style '" + s.style + "'");
  }
}

// Non-finite points become blank lines, which break a line series there.
void datablock(std::ostringstream& o, const std::string& name, const Series& s) {
  o << '$' << name << " << EOD\n";
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
      o << number(s.x[i]) << ' ' << number(s.y[i]) << '\n';
    else
      o << '\n';
  }
  o << "EOD\n";
}

bool has_points(const Series& s) {
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

// Equal axes: a square panel whose x and y ranges have the same length, centred on the data, so a
// tall footprint keeps a readable width (gnuplot's "size ratio -1" would make the panel narrow).
void equal_axes(std::ostringstream& o, const Panel& p) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]);
        x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]);
        y1 = std::max(y1, s.y[i]);
      }
  if (!(x1 >= x0)) return;  // no finite point: the empty frame below
  double half = 0.525 * std::max(x1 - x0, y1 - y0);
  if (!(half > 0.0)) half = 1.0;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  o << "set size square\nset xrange [" << cx - half << ':' << cx + half << "]\nset yrange [" << cy - half << ':'
    << cy + half << "]\n";
}

}  // namespace

std::string gnuplot_script(const Figure& f, const std::filesystem::path& png) {
  if (f.panels.empty()) throw std::invalid_argument("a figure needs at least one panel");
  if (f.columns < 1 || f.width_px < 16 || f.height_px < 16)
    throw std::invalid_argument("columns must be >= 1 and the size at least 16 x 16 pixels");
  for (std::size_t i = 0; i < f.panels.size(); ++i) check(f.panels[i], i);
  const std::size_t columns = static_cast<std::size_t>(f.columns);
  const std::size_t rows = (f.panels.size() + columns - 1) / columns;

  std::ostringstream o;
  o << "set terminal pngcairo noenhanced size " << f.width_px << ',' << f.height_px << " font \"sans,10\"\n";
  o << "set output " << quoted(png.string()) << '\n';
  for (std::size_t pi = 0; pi < f.panels.size(); ++pi)
    for (std::size_t si = 0; si < f.panels[pi].series.size(); ++si)
      if (has_points(f.panels[pi].series[si]))
        datablock(o, "d" + std::to_string(pi) + "_" + std::to_string(si), f.panels[pi].series[si]);
  o << "set multiplot layout " << rows << ',' << columns << " title " << quoted(f.title) << '\n';
  for (std::size_t pi = 0; pi < f.panels.size(); ++pi) {
    const Panel& p = f.panels[pi];
    o << "unset logscale\nset autoscale\nset grid\nset key top right\n";
    if (p.equal_axes) equal_axes(o, p);
    else o << "set size noratio\n";
    if (p.log_y) o << "set logscale y\n";
    o << "set title " << quoted(p.title) << "\nset xlabel " << quoted(p.xlabel) << "\nset ylabel "
      << quoted(p.ylabel) << '\n';
    std::string plots;
    for (std::size_t si = 0; si < p.series.size(); ++si) {
      const Series& s = p.series[si];
      if (!has_points(s)) continue;
      if (!plots.empty()) plots += ", ";
      plots += "$d" + std::to_string(pi) + "_" + std::to_string(si) + " using 1:2 with " + s.style +
               (s.label.empty() ? std::string(" notitle") : " title " + quoted(s.label));
    }
    if (plots.empty())  // nothing to draw: an empty frame, so the layout keeps its place
      o << "unset logscale\nset xrange [0:1]\nset yrange [0:1]\nplot 2 notitle\nset autoscale\n";
    else
      o << "plot " << plots << '\n';
  }
  o << "unset multiplot\nset output\n";
  return o.str();
}

}  // namespace gnc::plot
