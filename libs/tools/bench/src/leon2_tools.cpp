#include "leon2_tools.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace gnc::bench::detail {

const std::string& leon2_scripts() {
  static const std::string s = GNC_LEON2_SCRIPTS;
  return s;
}

std::string run_capture(const std::string& cmd) {
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + cmd);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  if (::pclose(p) != 0) throw std::runtime_error("failed: " + cmd + "\n" + out);
  return out;
}

std::string symbol(const std::string& image, const std::string& name) {
  std::istringstream in(run_capture("sparc64-linux-gnu-nm " + image));
  std::string addr, type, sym;
  while (in >> addr >> type >> sym)
    if (sym == name) return addr;
  throw std::runtime_error(image + " has no symbol " + name);
}

std::string icount_plugin_arg(const std::string& image, const std::string& counts_file) {
  const std::string so = run_capture(leon2_scripts() + "/build-plugin.sh");
  const std::string plugin = so.substr(0, so.find_last_not_of("\n") + 1);
  return plugin + ",begin=" + symbol(image, "leon2_mark_begin") + ",end=" + symbol(image, "leon2_mark_end") +
         ",out=" + counts_file;
}

std::vector<std::pair<double, double>> counted_intervals(const std::string& counts_file) {
  std::istringstream in(run_capture(leon2_scripts() + "/cycles.sh " + counts_file));
  std::vector<std::pair<double, double>> calls;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string w, idx, k1, k2, k3;
    double ins = 0, cyc = 0, us = 0;
    if (l >> w >> idx >> k1 >> ins >> k2 >> cyc >> k3 >> us && w == "call") calls.emplace_back(ins, us);
  }
  return calls;
}

}  // namespace gnc::bench::detail
