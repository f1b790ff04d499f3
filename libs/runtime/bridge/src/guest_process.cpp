#include "gnc/bridge/guest_process.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "gnc/bridge/guest_image.hpp"

namespace gnc::bridge {

namespace {

bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + tool).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) return false;
    start = end + 1;
  }
}

void require_tool(const std::string& tool, const std::string& package) {
  if (!on_path(tool))
    throw std::runtime_error(tool + " not found: install the Debian package " + package +
                             " (scripts/install-deps.sh --leon2)");
}

void require_file(const std::string& path, const std::string& what) {
  if (::access(path.c_str(), R_OK) != 0) throw std::runtime_error(what + " not found: " + path);
}

// A guest image (or the ROM) of BUILD/leon2: says how to build it.
void require_image(const std::string& path) {
  if (::access(path.c_str(), R_OK) == 0) return;
  throw std::runtime_error(missing_image_message(path));
}

// fork + exec with the given fds as the child's stdin/stdout (-1: inherit).
int spawn(const std::vector<std::string>& args, int in_fd, int out_fd, const std::vector<int>& close_in_child) {
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (std::string& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    if (in_fd >= 0) ::dup2(in_fd, 0);
    if (out_fd >= 0) ::dup2(out_fd, 1);
    for (int fd : close_in_child) ::close(fd);
    ::signal(SIGPIPE, SIG_DFL);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  return pid;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

std::unique_ptr<GuestLink> start_piped(const GuestCommand& c) {
  int to_guest[2], from_guest[2];
  if (::pipe2(to_guest, O_CLOEXEC) != 0 || ::pipe2(from_guest, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  const std::vector<std::string> cmd = guest_command_line(c);
  const int pid = spawn(cmd, to_guest[0], from_guest[1], {});
  ::close(to_guest[0]);
  ::close(from_guest[1]);
  return std::make_unique<GuestLink>(from_guest[0], to_guest[1], pid, joined(cmd));
}

std::unique_ptr<GuestLink> start_bare(const GuestCommand& c) {
  const int ls = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (ls < 0) throw std::runtime_error(std::string("socket failed: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only
  a.sin_port = 0;                              // a free port
  socklen_t len = sizeof a;
  if (::bind(ls, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(ls, 1) != 0 ||
      ::getsockname(ls, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string e = std::strerror(errno);
    ::close(ls);
    throw std::runtime_error("cannot listen on 127.0.0.1: " + e);
  }
  const int port = ntohs(a.sin_port);
  const std::vector<std::string> cmd = guest_command_line(c, port);
  const int pid = spawn(cmd, -1, -1, {});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(c.connect_timeout_s);
  int fd = -1;
  while (fd < 0) {
    pollfd p{ls, POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) fd = ::accept4(ls, nullptr, nullptr, SOCK_CLOEXEC);
    int st = 0;
    const bool ended = ::waitpid(pid, &st, WNOHANG) == pid;
    if (fd < 0 && (ended || std::chrono::steady_clock::now() > deadline)) {
      ::close(ls);
      if (!ended) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &st, 0);
      }
      throw std::runtime_error("qemu-system-sparc did not connect its UART to 127.0.0.1:" + std::to_string(port) +
                               (ended ? " (it exited with status " + std::to_string(WEXITSTATUS(st)) + ")"
                                      : " within " + std::to_string(c.connect_timeout_s) + " s") +
                               ": " + joined(cmd));
    }
  }
  ::close(ls);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return std::make_unique<GuestLink>(fd, fd, pid, joined(cmd));
}

}  // namespace

std::vector<std::string> guest_command_line(const GuestCommand& c, int port) {
  std::vector<std::string> v;
  switch (c.mode) {
    case GuestMode::Bare:
      v = {"qemu-system-sparc", "-M", "leon3_generic", "-cpu", "LEON2", "-m", std::to_string(c.ram_mb) + "M",
           "-display", "none", "-monitor", "none", "-chardev",
           "socket,id=s0,host=127.0.0.1,port=" + std::to_string(port) + ",nodelay=on", "-serial", "chardev:s0",
           "-bios", c.rom, "-kernel", c.image};
      if (!c.load_file.empty()) {
        char addr[16];
        std::snprintf(addr, sizeof addr, "0x%08x", static_cast<unsigned>(c.load_address));
        v.insert(v.end(), {"-device", "loader,file=" + c.load_file + ",addr=" + addr + ",force-raw=on"});
      }
      break;
    case GuestMode::User: v = {"qemu-sparc", "-cpu", "LEON2"}; break;
    case GuestMode::Native: break;
  }
  v.insert(v.end(), c.extra.begin(), c.extra.end());
  if (c.mode != GuestMode::Bare) v.push_back(c.image);
  return v;
}

void check_guest(const GuestCommand& c) {
  switch (c.mode) {
    case GuestMode::Bare:
      require_tool("qemu-system-sparc", "qemu-system-sparc");
      require_image(c.image);
      require_image(c.rom);
      return;
    case GuestMode::User:
      require_tool("qemu-sparc", "qemu-user");
      require_image(c.image);
      return;
    case GuestMode::Native: require_file(c.image, "guest program"); return;
  }
}

std::unique_ptr<GuestLink> start_guest(const GuestCommand& c) {
  ::signal(SIGPIPE, SIG_IGN);  // a dead guest is a failed write, not a signal
  check_guest(c);
  return c.mode == GuestMode::Bare ? start_bare(c) : start_piped(c);
}

}  // namespace gnc::bridge
