// Running the gnc binary from a test: exit code and stderr of a shell command.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace gnc_test {

struct Result {
  int code = -1;
  std::string err;
};

// Runs a shell command; stdout is discarded, stderr captured.
inline Result run(const std::string& cmd) {
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() / ("gnc_launch_test_" + std::to_string(::getpid()) + ".err");
  const int st = std::system((cmd + " >/dev/null 2>" + err_file.string()).c_str());
  Result r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream f(err_file);
  r.err.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return r;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

}  // namespace gnc_test
