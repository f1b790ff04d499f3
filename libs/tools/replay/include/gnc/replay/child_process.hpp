// One child process (a node executable), its stderr and stdout in a log file; it gets
// SIGTERM when this process dies (PR_SET_PDEATHSIG).
#pragma once

#include <string>
#include <vector>

namespace gnc::replay {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with argv; throws std::runtime_error when it cannot.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  // ends a child still running (SIGTERM, then SIGKILL)
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running();
  // Waits up to timeout_s; false when it is still running.
  bool wait(double timeout_s);
  // SIGTERM, then SIGKILL after grace_s; reaps it.
  void terminate(double grace_s);
  // "exit 0", "killed by signal 9 (Killed)"; "running" while it runs.
  std::string status_text() const;
  bool exited_cleanly() const;  // ended with exit 0
  int pid() const { return pid_; }

 private:
  int pid_ = -1;
  int status_ = 0;
  bool done_ = false;
  bool reap(int options);  // wait4; true when it has ended
};

}  // namespace gnc::replay
