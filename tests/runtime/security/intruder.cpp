#include "intruder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace gnc::security::test {

Intruder::Intruder(int domain, const std::vector<std::string>& args, double seconds) {
  static int count = 0;
  out_ = (std::filesystem::temp_directory_path() /
          ("gnc_intruder_" + std::to_string(::getpid()) + "_" + std::to_string(count++) + ".json"))
             .string();
  std::vector<std::string> all{GNC_SECURITY_INTRUDER, std::to_string(domain), std::to_string(seconds)};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int fd = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(fd, 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
}

Intruder::~Intruder() {
  if (pid_ > 0) stop();
}

nlohmann::json Intruder::stop() {
  if (pid_ <= 0) return {};
  ::kill(pid_, SIGTERM);
  int st = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (::waitpid(pid_, &st, WNOHANG) != pid_) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &st, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = -1;
  std::ifstream f(out_);
  std::string report;
  for (std::string line; std::getline(f, line);)
    if (!line.empty() && line.front() == '{') report = line;
  std::filesystem::remove(out_);
  return report.empty() ? nlohmann::json() : nlohmann::json::parse(report);
}

}  // namespace gnc::security::test
