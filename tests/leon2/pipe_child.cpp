#include "pipe_child.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "frame.hpp"

namespace leon2link {

Child::Child(const std::vector<std::string> &argv) {
  int in[2], out[2];
  if (pipe(in) != 0) return;
  if (pipe(out) != 0) {
    close(in[0]);
    close(in[1]);
    return;
  }
  pid_ = fork();
  if (pid_ == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    close(in[0]);
    close(in[1]);
    close(out[0]);
    close(out[1]);
    std::vector<char *> args;
    for (const auto &a : argv) args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  to_ = in[1];
  from_ = out[0];
}

int Child::finish() {
  if (pid_ <= 0) return -1;
  if (to_ >= 0) close(to_);
  to_ = -1;
  int st = 0;
  waitpid(pid_, &st, 0);
  pid_ = -1;
  if (from_ >= 0) close(from_);
  from_ = -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void Child::terminate() {
  if (pid_ > 0) kill(pid_, SIGTERM);
  finish();
}

Child::~Child() { finish(); }

Listener::Listener() {
  fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) return;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (bind(fd_, reinterpret_cast<sockaddr *>(&a), sizeof a) != 0 || listen(fd_, 1) != 0 ||
      getsockname(fd_, reinterpret_cast<sockaddr *>(&a), &len) != 0) {
    close(fd_);
    fd_ = -1;
    return;
  }
  port_ = ntohs(a.sin_port);
}

Listener::~Listener() {
  if (fd_ >= 0) close(fd_);
}

int Listener::accept_one(int timeout_ms) {
  if (fd_ < 0) return -1;
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) != 1) return -1;
  const int s = accept(fd_, nullptr, nullptr);
  if (s < 0) return -1;
  const int one = 1;
  setsockopt(s, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return s;
}

bool read_exact(int fd, std::uint8_t *p, std::size_t n) {
  while (n > 0) {
    const ssize_t got = read(fd, p, n);
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

bool send_request(int fd, std::uint32_t seq, const leon2demo::Osc &s0, std::uint32_t steps) {
  const std::vector<std::uint8_t> f = leon2frame::request_frame({seq, s0.x, s0.v, steps});
  return write(fd, f.data(), f.size()) == static_cast<ssize_t>(f.size());
}

bool read_reply(int fd, Reply *r) {
  // One whole frame: header, payload and CRC, then the wire decoder checks it.
  std::uint8_t f[gnc::wire::kOverheadBytes + leon2frame::kReplyLen];
  if (!read_exact(fd, f, sizeof f)) return false;
  gnc::wire::FrameDecoder d;
  d.push(f, sizeof f);
  gnc::wire::Frame frame;
  leon2frame::Reply rep;
  if (!d.next(frame) || !leon2frame::decode(frame, &rep)) return false;
  *r = {rep.seq, rep.x, rep.v};
  return true;
}

}  // namespace leon2link
