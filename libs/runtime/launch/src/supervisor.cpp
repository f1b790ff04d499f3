#include "gnc/launch/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "gnc/dds/shm_clean.hpp"
#include "gnc/launch/heartbeat.hpp"

namespace gnc::launch {

namespace {

std::atomic<int> g_interrupt{0};
extern "C" void on_interrupt(int sig) { g_interrupt = sig; }

using Clock = std::chrono::steady_clock;

// A child's heartbeat socket (heartbeat.hpp) and when it last beat.
struct Heartbeat {
  int fd = -1;
  Clock::time_point last;
  bool beating = false;  // a first beat arrived
  bool closed = false;   // the child closed its end (it is exiting)
};

// Starts exe with args and the child end of a heartbeat socket pair (--heartbeat-fd); returns
// the pid and stores the supervisor's end in beat.
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const std::vector<std::string>& env,
            Heartbeat& beat) {
  int pair[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0, pair) != 0)
    throw std::runtime_error(std::string("socketpair failed: ") + std::strerror(errno));
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  argv_s.insert(argv_s.end(), {kHeartbeatFdOption, std::to_string(pair[1])});
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s = env;  // replacing inherited variables of the same names
  auto replaced = [&env](const char* e) {
    for (const std::string& x : env)
      if (std::strncmp(e, x.c_str(), x.find('=') + 1) == 0) return true;
    return false;
  };
  for (char** e = environ; *e != nullptr; ++e)
    if (!replaced(*e)) env_s.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pair[0]);
    ::close(pair[1]);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::fcntl(pair[1], F_SETFD, 0);  // this one end survives the exec
    ::execve(exe.c_str(), argv.data(), envp.data());
    std::fprintf(stderr, "cannot start %s: %s\n", exe.c_str(), std::strerror(errno));
    ::_exit(127);
  }
  ::close(pair[1]);
  beat = {pair[0], Clock::now(), false, false};
  return pid;
}

// Takes every heartbeat byte waiting on the socket.
void receive(Heartbeat& b, Clock::time_point now) {
  if (b.closed) return;
  char buf[256];
  for (;;) {
    const ssize_t n = ::recv(b.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n > 0) {
      b.last = now;
      b.beating = true;
    } else {
      if (n == 0) b.closed = true;
      return;
    }
  }
}

// "stopped by a signal" for a SIGSTOPped process, else its /proc state letter.
std::string process_state(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  std::getline(f, stat);
  const std::size_t paren = stat.rfind(')');
  if (paren == std::string::npos || paren + 2 >= stat.size()) return "state unknown";
  const char st = stat[paren + 2];
  if (st == 'T' || st == 't') return "the process is stopped";
  return std::string("process state ") + st;
}

// Ends every child still running: SIGTERM, then SIGKILL after the grace period.
void end_children(std::vector<ChildReport>& children, std::vector<bool>& running, double grace_s) {
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (!running[i]) continue;
    ::kill(children[i].pid, SIGTERM);
    ::kill(children[i].pid, SIGCONT);  // a stopped node takes its SIGTERM (and frees its shared memory)
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  for (;;) {
    bool any = false;
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (!running[i]) continue;
      int st = 0;
      if (::waitpid(children[i].pid, &st, WNOHANG) == children[i].pid) {
        running[i] = false;
        if (WIFEXITED(st)) children[i].exit_code = WEXITSTATUS(st);
        if (WIFSIGNALED(st)) children[i].signal = WTERMSIG(st);
      } else {
        any = true;
      }
    }
    if (!any) return;
    if (std::chrono::steady_clock::now() > deadline) {
      for (std::size_t i = 0; i < children.size(); ++i)
        if (running[i]) ::kill(children[i].pid, SIGKILL);
      for (std::size_t i = 0; i < children.size(); ++i) {
        if (!running[i]) continue;
        int st = 0;
        ::waitpid(children[i].pid, &st, 0);
        running[i] = false;
        if (WIFSIGNALED(st)) children[i].signal = WTERMSIG(st);
      }
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

std::string ChildReport::status_text() const {
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  if (exit_code == 3) return "exit 3 (an input did not arrive in time: see the node's message)";
  return "exit " + std::to_string(exit_code);
}

std::string node_executable(msg::NodeId id) {
  std::string n = std::string("gnc-") + msg::node_name(id);
  for (char& c : n)
    if (c == '_') c = '-';
  return n;
}

SupervisedRun supervise(const std::vector<msg::NodeId>& nodes, const std::string& bin_dir,
                        const std::vector<std::string>& args, const SuperviseOptions& o, std::ostream& err) {
  SupervisedRun run;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  struct sigaction old_int {}, old_term {};
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);
  g_interrupt = 0;
  std::vector<bool> running;
  std::vector<Heartbeat> beats;
  for (msg::NodeId id : nodes) {
    ChildReport c;
    c.node = id;
    const auto named = o.executables.find(id);
    c.executable = bin_dir + "/" + (named != o.executables.end() ? named->second : node_executable(id));
    if (::access(c.executable.c_str(), X_OK) != 0) {
      run.message = "node executable missing: " + c.executable;
      end_children(run.children, running, 2.0);
      return run;
    }
    beats.emplace_back();
    c.pid = spawn(c.executable, args, o.env, beats.back());
    run.children.push_back(c);
    running.push_back(true);
  }
  const auto silence_limit = std::chrono::duration<double>(heartbeat_silence_limit_s(o.timeout_s));
  const auto start_limit = std::chrono::duration<double>(o.timeout_s);
  std::size_t left = run.children.size();
  bool environment_done = false;
  while (left > 0) {
    if (g_interrupt) {
      run.message = std::string("interrupted by ") + ::strsignal(g_interrupt);
      break;
    }
    // Only this launch's children (several launches may run in one process, e.g. gnc mc).
    bool reaped = false;
    for (std::size_t i = 0; i < run.children.size(); ++i) {
      ChildReport& c = run.children[i];
      int st = 0;
      if (!running[i] || ::waitpid(c.pid, &st, WNOHANG) != c.pid) continue;
      reaped = true;
      running[i] = false;
      --left;
      if (WIFEXITED(st)) c.exit_code = WEXITSTATUS(st);
      if (WIFSIGNALED(st)) c.signal = WTERMSIG(st);
      const bool ok = c.signal == 0 && c.exit_code == 0;
      if (c.node == msg::NodeId::Environment) environment_done = ok;
      if (!ok && run.message.empty())
        run.message = std::string("node ") + msg::node_name(c.node) + " (pid " + std::to_string(c.pid) + ") " + c.status_text();
    }
    // A node whose heartbeat fell silent has stopped answering: it is named, not the nodes that
    // starve behind it.
    const auto now = Clock::now();
    for (std::size_t i = 0; i < run.children.size() && run.message.empty(); ++i) {
      Heartbeat& b = beats[i];
      receive(b, now);
      if (!running[i] || b.closed || now - b.last <= (b.beating ? silence_limit : start_limit)) continue;
      char silent[32];
      std::snprintf(silent, sizeof silent, "%.1f", std::chrono::duration<double>(now - b.last).count());
      const ChildReport& c = run.children[i];
      run.message = std::string("node ") + msg::node_name(c.node) + " (pid " + std::to_string(c.pid) +
                    ") stopped answering: no heartbeat for " + silent + " s" + (b.beating ? "" : " since it started") +
                    " (" + process_state(c.pid) + ")";
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!run.message.empty()) break;
  }
  for (const Heartbeat& b : beats) ::close(b.fd);
  // After a failure, or once the environment has finished, the rest get a grace period.
  end_children(run.children, running, run.message.empty() ? 10.0 : 2.0);
  for (const ChildReport& c : run.children)
    if ((c.signal || c.exit_code != 0) && run.message.empty())
      run.message = std::string("node ") + msg::node_name(c.node) + " (pid " + std::to_string(c.pid) + ") " + c.status_text();
  run.completed = environment_done && run.message.empty();
  const dds::ShmCleanReport shm = dds::clean_stale_shm(o.domain_id);
  const int ports = o.exclusive_domain ? dds::remove_domain_ports(o.domain_id) : 0;
  if (shm.segments_removed + shm.ports_removed + ports > 0)
    err << "removed " << shm.segments_removed << " stale shared-memory segments and " << shm.ports_removed + ports
        << " port files of domain " << o.domain_id << "\n";
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  return run;
}

}  // namespace gnc::launch
