// Helpers of the LEON2 measurements: shell commands, guest symbols, the icount plugin and the
// cycle model (scripts/leon2/cycles.sh).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gnc::bench::detail {

// Runs cmd through the shell and returns its stdout; throws std::runtime_error (with the output)
// on a non-zero exit.
std::string run_capture(const std::string& cmd);
// Hex address of a symbol of a SPARC image (sparc64-linux-gnu-nm).
std::string symbol(const std::string& image, const std::string& name);
// The -plugin argument that counts between the image's markers into counts_file.
std::string icount_plugin_arg(const std::string& image, const std::string& counts_file);
// Every interval of the plugin's file: (instructions, estimated us at 80 MHz).
std::vector<std::pair<double, double>> counted_intervals(const std::string& counts_file);
// scripts/leon2
const std::string& leon2_scripts();

}  // namespace gnc::bench::detail
