// Node heartbeats (docs/architecture.md): the supervisor gives every node process one end of a
// Unix socket pair (`--heartbeat-fd N`); a thread of the node sends one byte on it every
// heartbeat_period_s. A node whose heartbeat stays silent for heartbeat_silence_limit_s (half of
// transport.timeout_s, so before any node starved of its inputs gives up) has stopped answering
// (stopped by a signal, or not scheduled at all), and the supervisor ends the run naming it.
// Before its first heartbeat a node has transport.timeout_s to start (load the scenario).
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

namespace gnc::launch {

inline constexpr const char* kHeartbeatFdOption = "--heartbeat-fd";

double heartbeat_period_s(double timeout_s);         // min(0.1 s, a tenth of the silence limit)
double heartbeat_silence_limit_s(double timeout_s);  // timeout_s / 2

// Sends a heartbeat on fd every period_s from its own thread until destroyed; fd < 0: nothing.
// The descriptor is made close-on-exec, so processes the node starts do not beat for it.
class HeartbeatSender {
 public:
  HeartbeatSender(int fd, double period_s);
  ~HeartbeatSender();
  HeartbeatSender(const HeartbeatSender&) = delete;
  HeartbeatSender& operator=(const HeartbeatSender&) = delete;

 private:
  int fd_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace gnc::launch
