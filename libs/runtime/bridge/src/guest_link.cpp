#include "gnc/bridge/guest_link.hpp"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

namespace gnc::bridge {

GuestLink::GuestLink(int read_fd, int write_fd, int pid, std::string description)
    : read_fd_(read_fd), write_fd_(write_fd), pid_(pid), description_(std::move(description)) {}

GuestLink::~GuestLink() {
  if (read_fd_ >= 0) ::close(read_fd_);
  if (write_fd_ >= 0 && write_fd_ != read_fd_) ::close(write_fd_);
  if (pid_ <= 0 || reaped_) return;
  ::kill(pid_, SIGCONT);
  ::kill(pid_, SIGTERM);
  for (int i = 0; i < 100; ++i) {  // 1 s grace
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, &status_, 0);
}

bool GuestLink::write(const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(write_fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

int GuestLink::read_some(std::uint8_t* p, std::size_t n, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    pollfd pfd{read_fd_, POLLIN, 0};
    const int r = ::poll(&pfd, 1, left > 0 ? static_cast<int>(left * 1000.0) + 1 : 0);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return 0;
    if (r < 0) return -1;
    const ssize_t got = ::read(read_fd_, p, n);
    if (got < 0 && errno == EINTR) continue;
    return got > 0 ? static_cast<int>(got) : -1;
  }
}

std::string GuestLink::process_state() {
  if (pid_ <= 0) return "no process";
  if (!reaped_) {
    if (::waitpid(pid_, &status_, WNOHANG) != pid_) return "running";
    reaped_ = true;
  }
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_))
    return "killed by signal " + std::to_string(WTERMSIG(status_)) + " (" + ::strsignal(WTERMSIG(status_)) + ")";
  return "ended";
}

bool GuestLink::finish(double timeout_s) {
  if (write_fd_ != read_fd_) ::close(write_fd_);
  else ::shutdown(write_fd_, SHUT_WR);
  write_fd_ = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (pid_ > 0 && !reaped_) {
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
    else if (std::chrono::steady_clock::now() > deadline) return false;
    else std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

void GuestLink::signal(int sig) {
  if (pid_ > 0 && !reaped_) ::kill(pid_, sig);
}

}  // namespace gnc::bridge
