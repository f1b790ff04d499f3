// Host side of the LEON2 test loop (frame.hpp): a child process (QEMU) with its stdin and
// stdout on pipes, and the framed request/reply exchange over any pair of file descriptors.
#pragma once
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "demo_workload.hpp"

namespace leon2link {

class Child {
 public:
  explicit Child(const std::vector<std::string> &argv);  // execvp(argv[0], argv)
  Child(const Child &) = delete;
  Child &operator=(const Child &) = delete;
  ~Child();
  bool started() const { return pid_ > 0; }
  int to() const { return to_; }      // the child's stdin
  int from() const { return from_; }  // the child's stdout
  int finish();                       // closes its stdin, waits; its exit status or -1
  void terminate();                   // SIGTERM, then finish()

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
};

struct Reply {
  std::uint32_t seq;
  double x, v;
};

// A TCP listener on 127.0.0.1 (ephemeral port) for the guest's UART link.
class Listener {
 public:
  Listener();
  Listener(const Listener &) = delete;
  Listener &operator=(const Listener &) = delete;
  ~Listener();
  int port() const { return port_; }
  int accept_one(int timeout_ms);  // the connected socket (TCP_NODELAY), or -1

 private:
  int fd_ = -1, port_ = 0;
};

bool read_exact(int fd, std::uint8_t *p, std::size_t n);
bool send_request(int fd, std::uint32_t seq, const leon2demo::Osc &s0, std::uint32_t steps);
bool read_reply(int fd, Reply *r);  // false on end of input or a malformed frame

}  // namespace leon2link
