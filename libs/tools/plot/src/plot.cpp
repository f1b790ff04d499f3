#include "gnc/plot/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gnuplot_script.hpp"

extern char** environ;

namespace gnc::plot {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `gnuplot SCRIPT` with stderr into ERR; returns the exit status (127: not started).
int run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::string arg0 = "gnuplot", arg1 = script.string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

bool available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && access((std::filesystem::path(d) / "gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

void write_png(const Figure& figure, const std::filesystem::path& png) {
  const std::string where = png.string() + ": ";
  if (!available())
    throw PlotError(where + "gnuplot not found on PATH (install it: apt-get install gnuplot-nox)");
  const std::filesystem::path tmp_png = png.string() + ".tmp";
  std::string script;
  try {
    script = gnuplot_script(figure, tmp_png);
  } catch (const std::invalid_argument& e) {
    throw PlotError(where + e.what());
  }
  const std::filesystem::path gp = png.string() + ".gp.tmp", err = png.string() + ".err.tmp";
  {
    std::ofstream out(gp);
    out << script;
    if (!out.flush()) throw PlotError(where + "cannot write the gnuplot script " + gp.string());
  }
  const int status = run_gnuplot(gp, err);
  const std::string message = read_all(err);
  std::error_code ec;
  std::filesystem::remove(gp, ec);
  std::filesystem::remove(err, ec);
  if (status != 0 || !std::filesystem::exists(tmp_png)) {
    std::filesystem::remove(tmp_png, ec);
    throw PlotError(where + "gnuplot failed (status " + std::to_string(status) + "): " + message);
  }
  std::filesystem::rename(tmp_png, png, ec);
  if (ec) throw PlotError(where + "cannot rename " + tmp_png.string() + ": " + ec.message());
}

Series circle(double cx, double cy, double radius, std::string label, int points) {
  Series s;
  s.label = std::move(label);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < points; ++i) {
    const double a = 2.0 * pi * i / (points - 1);
    s.x.push_back(cx + radius * std::cos(a));
    s.y.push_back(cy + radius * std::sin(a));
  }
  return s;
}

}  // namespace gnc::plot
