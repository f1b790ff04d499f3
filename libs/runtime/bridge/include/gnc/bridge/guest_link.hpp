// A byte link to the guidance guest (a pipe pair to qemu-sparc, or the TCP socket of
// qemu-system-sparc's UART) and the process behind it. The link owns the process: destroying it
// closes the link and ends the process (SIGTERM, then SIGKILL) and reaps it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gnc::bridge {

class GuestLink {
 public:
  // read_fd/write_fd may be equal (socket); pid: the guest process (0: none).
  GuestLink(int read_fd, int write_fd, int pid, std::string description);
  ~GuestLink();
  GuestLink(const GuestLink&) = delete;
  GuestLink& operator=(const GuestLink&) = delete;

  // Writes all bytes; false if the guest closed the link.
  bool write(const std::vector<std::uint8_t>& bytes);
  // Up to n bytes: > 0 read, 0 nothing within timeout_s, -1 link closed.
  int read_some(std::uint8_t* p, std::size_t n, double timeout_s);

  int pid() const { return pid_; }
  const std::string& description() const { return description_; }
  // "running", "exited with status 3", "killed by signal 9 (Killed)" (reaps if it has ended).
  std::string process_state();
  // Closes the bridge's side and waits up to timeout_s for the guest to exit by itself (end of
  // input); true if it did. (The instruction-counting plugin writes its file at exit.)
  bool finish(double timeout_s);
  // Stops/resumes the guest process (fault injection in tests: a guest that stops answering).
  void signal(int sig);

 private:
  int read_fd_, write_fd_, pid_;
  std::string description_;
  bool reaped_ = false;
  int status_ = 0;
};

}  // namespace gnc::bridge
