#include "gnc/launch/heartbeat.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

namespace gnc::launch {

double heartbeat_silence_limit_s(double timeout_s) { return timeout_s / 2.0; }

double heartbeat_period_s(double timeout_s) { return std::min(0.1, heartbeat_silence_limit_s(timeout_s) / 10.0); }

HeartbeatSender::HeartbeatSender(int fd, double period_s) : fd_(fd) {
  if (fd_ < 0) return;
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
  thread_ = std::thread([this, period_s] {
    const auto period = std::chrono::duration<double>(period_s);
    std::unique_lock<std::mutex> lk(mutex_);
    while (!stop_) {
      // A full socket (supervisor not reading) or a gone supervisor: skip this beat, no SIGPIPE.
      (void)!::send(fd_, "h", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
      wake_.wait_for(lk, period, [this] { return stop_; });
    }
  });
}

HeartbeatSender::~HeartbeatSender() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lk(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  ::close(fd_);
}

}  // namespace gnc::launch
