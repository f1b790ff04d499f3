#include "gnc/campaign/run_worker.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "gnc/dds/shm_clean.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/launch.hpp"
#include "gnc/scenario/load.hpp"

namespace gnc::campaign {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kStartLimitS = 120;  // a worker's start-up, however loaded the machine

std::string frame(const std::string& bytes) { return std::to_string(bytes.size()) + "\n" + bytes; }

bool write_all(int fd, const std::string& s, bool socket) {
  size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = socket ? ::send(fd, s.data() + off, s.size() - off, MSG_NOSIGNAL)
                             : ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<size_t>(n);
  }
  return true;
}

// Frames read from a descriptor, with an optional deadline.
class FrameReader {
 public:
  enum class End { Frame, Eof, Timeout, Malformed };
  explicit FrameReader(int fd) : fd_(fd) {}
  // The next frame into out; deadline: none when not set.
  End next(std::string& out, const Clock::time_point* deadline = nullptr) {
    for (;;) {
      const size_t nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        if (nl == 0 || nl > 19 || buffer_.find_first_not_of("0123456789") < nl) return End::Malformed;
        const size_t n = std::stoull(buffer_.substr(0, nl));
        if (buffer_.size() >= nl + 1 + n) {
          out = buffer_.substr(nl + 1, n);
          buffer_.erase(0, nl + 1 + n);
          return End::Frame;
        }
      } else if (buffer_.size() > 19) {
        return End::Malformed;
      }
      if (deadline) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
        if (left <= 0) return End::Timeout;
        pollfd p{fd_, POLLIN, 0};
        const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000 * 1000)));
        if (r < 0 && errno == EINTR) continue;
        if (r == 0) continue;  // re-check the deadline
      }
      char chunk[1 << 16];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return End::Eof;
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
};

std::string how_ended(int status) {
  if (WIFSIGNALED(status))
    return "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error(p.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// One run through the distributed nodes (gnc launch) in a private temporary folder.
void fly_dds(const std::string& yaml, const std::string& bin_dir, std::string& summary, std::string& trajectory) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = fs::temp_directory_path() /
      ("gnc_mc_worker_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct Cleanup {
    fs::path d;
    ~Cleanup() { std::error_code ec; fs::remove_all(d, ec); }
  } cleanup{dir};
  { std::ofstream(dir / "case.yaml") << yaml; }
  launch::LaunchOptions o;
  o.scenario_path = (dir / "case.yaml").string();
  o.out_dir = (dir / "out").string();
  o.bin_dir = bin_dir;
  std::ostringstream out, err;
  const int rc = launch::launch(o, out, err);
  if (!fs::exists(dir / "out" / "summary.json"))
    throw std::runtime_error("gnc launch exited " + std::to_string(rc) + ": " + err.str());
  summary = read_text(dir / "out" / "summary.json");
  trajectory = read_text(dir / "out" / "trajectory.csv");
}

void fly_in_process(const std::string& yaml, std::string& summary, std::string& trajectory) {
  const launch::InProcessRun r = launch::run_in_process(scenario::parse_scenario(yaml, "case.yaml", "."));
  summary = r.summary_json;
  trajectory = r.trajectory_csv;
}

}  // namespace

RunWorker::~RunWorker() { finish(); }

void RunWorker::finish() {
  if (pid_ > 0) stop(false);
}

void RunWorker::start() {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error(std::string("socketpair: ") + std::strerror(errno));
  std::vector<std::string> args = {setup_.executable, "mc", "worker"};
  if (setup_.dds) args.insert(args.end(), {"--transport", "dds"});
  if (!setup_.bin_dir.empty()) args.insert(args.end(), {"--bin-dir", setup_.bin_dir});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Descendants of a worker that outlive it (the node processes of a dds launch) become children
  // of this process, which ends and reaps them with the worker's group.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(sv[0]);
    ::close(sv[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(sv[1], 0);
    ::dup2(sv[1], 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so that the group exists before any kill below
  ::close(sv[1]);
  pid_ = pid;
  fd_ = sv[0];
  // The worker says when it is ready, so that its start-up (loading the program) does not count
  // against the first run's limit.
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(kStartLimitS);
  std::string ready;
  if (FrameReader(fd_).next(ready, &deadline) != FrameReader::End::Frame || ready != "ready") {
    const std::string how = stop(true);
    throw std::runtime_error("no answer within " + std::to_string(kStartLimitS) + " s (the worker " + how + ")");
  }
}

std::string RunWorker::stop(bool kill_now) {
  ::close(fd_);  // EOF: the worker ends after its current run
  fd_ = -1;
  siginfo_t info{};
  if (!kill_now) {
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    for (;;) {
      info.si_pid = 0;
      if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) break;
      if (Clock::now() > deadline) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  // The worker is a zombie or still running: its group id cannot be reused yet, so this reaches
  // only its own processes (e.g. the node processes of a dds launch).
  ::kill(-pid_, SIGKILL);
  int status = 0;
  rusage ru{};
  while (::wait4(pid_, &status, 0, &ru) < 0 && errno == EINTR) {
  }
  peak_rss_kb_ = std::max(peak_rss_kb_, static_cast<long>(ru.ru_maxrss));
  // Processes of the group that outlived the worker were handed to this process (a subreaper,
  // see start): reaped here, so that none is left to init.
  const auto until = Clock::now() + std::chrono::seconds(2);
  for (int st = 0;;) {
    const pid_t p = ::waitpid(-pid_, &st, WNOHANG);
    if (p < 0 && errno != EINTR) break;  // ECHILD: none left
    if (p == 0) {
      if (Clock::now() > until) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  pid_ = -1;
  return how_ended(status);
}

WorkerResult RunWorker::fly(const std::string& scenario_yaml, double timeout_s, const std::function<void(pid_t)>& started) {
  WorkerResult r;
  try {
    if (pid_ < 0) start();
  } catch (const std::exception& e) {
    r.failure = std::string("crashed: the worker did not start: ") + e.what();
    return r;
  }
  const bool limited = timeout_s > 0 && timeout_s < 1e9;  // beyond 30 years: no limit
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limited ? timeout_s : 0.0));
  const bool sent = write_all(fd_, frame(scenario_yaml), true);
  if (sent && started) started(pid_);
  FrameReader reader(fd_);
  std::string status;
  FrameReader::End end = sent ? FrameReader::End::Frame : FrameReader::End::Eof;
  for (std::string* part : {&status, &r.summary_json, &r.trajectory_csv}) {
    if (end != FrameReader::End::Frame) break;
    end = reader.next(*part, limited ? &deadline : nullptr);
  }
  if (end == FrameReader::End::Timeout) {
    stop(true);
    r.failure = "timeout: no result within " + seconds_text(timeout_s) + " s (--run-timeout); the run was ended";
  } else if (end != FrameReader::End::Frame) {
    r.failure = "crashed: the worker " + stop(end == FrameReader::End::Malformed) + " during the run";
  } else if (status != "ok") {
    r.failure = status;
  }
  if (!r.failure.empty()) {
    r.summary_json.clear();
    r.trajectory_csv.clear();
  }
  // Node processes killed with their worker leave their shared-memory files: the stale ones go.
  if (setup_.dds && end != FrameReader::End::Frame) dds::clean_stale_shm();
  return r;
}

int worker_main(bool dds, const std::string& bin_dir) {
  // The protocol moves to descriptors of its own (not inherited by the node processes of a dds
  // launch); stdin becomes /dev/null and whatever the run prints goes to stderr.
  const int in_fd = ::fcntl(0, F_DUPFD_CLOEXEC, 3);
  const int out = ::fcntl(1, F_DUPFD_CLOEXEC, 3);
  const int null = ::open("/dev/null", O_RDONLY);
  if (in_fd < 0 || out < 0 || null < 0 || ::dup2(null, 0) < 0 || ::dup2(2, 1) < 0) return 1;
  ::close(null);
  if (!write_all(out, frame("ready"), false)) return 1;
  FrameReader in(in_fd);
  for (;;) {
    std::string yaml;
    const FrameReader::End end = in.next(yaml);
    if (end == FrameReader::End::Eof) return 0;
    if (end != FrameReader::End::Frame) return 2;
    std::string status = "ok", summary, trajectory;
    try {
      if (dds) fly_dds(yaml, bin_dir, summary, trajectory);
      else fly_in_process(yaml, summary, trajectory);
    } catch (const std::exception& e) {
      status = std::string("exception: ") + e.what();
      summary.clear();
      trajectory.clear();
    }
    if (!write_all(out, frame(status) + frame(summary) + frame(trajectory), false)) return 1;
  }
}

}  // namespace gnc::campaign
