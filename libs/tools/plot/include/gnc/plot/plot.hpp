// PNG figures for reports (gnc prepare, gnc mc, gnc analyze): panels of x-y series drawn by
// gnuplot's pngcairo terminal (Debian package gnuplot-nox). Host only.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace gnc::plot {

struct Series {
  std::string label;           // legend entry; empty: none
  std::vector<double> x, y;    // same length; non-finite points break the line
  std::string style = "lines";  // gnuplot style: lines, points, linespoints, dots, boxes, impulses
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool equal_axes = false;  // one unit is as long on x as on y (footprints, ellipses)
  bool log_y = false;
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int columns = 1;  // panels per row
  int width_px = 1200, height_px = 800;
};

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes FIGURE to PNG (created or replaced). Throws PlotError naming the file when gnuplot is
// missing (with the package to install), when a series is malformed or when gnuplot fails.
void write_png(const Figure& figure, const std::filesystem::path& png);

// True when a gnuplot executable is on PATH.
bool available();

// A closed circle of RADIUS around (CX, CY) as a line series of POINTS points.
Series circle(double cx, double cy, double radius, std::string label, int points = 181);

}  // namespace gnc::plot
