// The gnuplot program that draws a Figure: data inline as datablocks, one multiplot panel per
// Panel. Throws std::invalid_argument for a malformed figure.
#pragma once

#include <filesystem>
#include <string>

#include "gnc/plot/plot.hpp"

namespace gnc::plot {

std::string gnuplot_script(const Figure& figure, const std::filesystem::path& png);

}  // namespace gnc::plot
