// Runs the LEON2 images (built by the leon2_images test) under QEMU and compares them with the
// same code built for the host: user mode (qemu-sparc -cpu LEON2), bare metal
// (qemu-system-sparc -M leon3_generic -cpu LEON2), the instruction-counting plugin, and the
// framed stdin/stdout loop. Skipped, naming the Debian package, when QEMU is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "demo_workload.hpp"
#include "frame.hpp"

namespace {

const std::string kImages = LEON2_IMAGE_DIR;
const std::string kScripts = LEON2_SCRIPTS_DIR;

bool have(const char *tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

#define REQUIRE_TOOL(tool, package) \
  if (!have(tool)) GTEST_SKIP() << tool << " not found: install the Debian package " << package

// Runs a shell command, returns its standard output and exit status.
std::string run(const std::string &cmd, int *status) {
  std::string out;
  FILE *p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

struct Line {
  char kind;
  std::uint64_t bits;
};

// Parses the demo output ("name E|L hex" lines, "done").
std::map<std::string, Line> parse(const std::string &out, bool *done) {
  std::map<std::string, Line> m;
  std::istringstream in(out);
  std::string line;
  *done = false;
  while (std::getline(in, line)) {
    if (line == "done") *done = true;
    char name[64], kind;
    char hex[32];
    if (std::sscanf(line.c_str(), "%63s %c %31s", name, &kind, hex) == 3 && std::strlen(hex) == 16)
      m[name] = Line{kind, std::strtoull(hex, nullptr, 16)};
  }
  return m;
}

double as_double(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}

// The LEON2 output against run_all() on the host: exact entries bit for bit, libm entries
// within 1e-12 relative (newlib's libm against glibc's).
void expect_matches_host(const std::string &out) {
  bool done = false;
  const auto guest = parse(out, &done);
  EXPECT_TRUE(done) << "no 'done' line in:\n" << out;
  leon2demo::Results host;
  leon2demo::run_all(host);
  ASSERT_EQ(static_cast<int>(guest.size()), host.n) << out;
  for (int i = 0; i < host.n; i++) {
    const leon2demo::Entry &e = host.entry[i];
    const auto it = guest.find(e.name);
    ASSERT_NE(it, guest.end()) << "missing " << e.name;
    if (e.kind == leon2demo::Kind::Exact) {
      EXPECT_EQ(it->second.bits, e.bits) << e.name << ": LEON2 and host differ";
    } else {
      const double g = as_double(it->second.bits), h = as_double(e.bits);
      EXPECT_LE(std::fabs(g - h), 1e-12 * std::fabs(h)) << e.name << ": " << g << " vs " << h;
    }
  }
}

TEST(Leon2Qemu, UserModeMatchesHost) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  int rc = -1;
  const std::string out = run(kScripts + "/run.sh --user " + kImages + "/demo_user.elf", &rc);
  ASSERT_EQ(rc, 0) << out;
  expect_matches_host(out);
}

TEST(Leon2Qemu, BareMetalMatchesHostAndExits) {
  REQUIRE_TOOL("qemu-system-sparc", "qemu-system-sparc");
  int rc = -1;
  const std::string out =
      run("timeout 120 " + kScripts + "/run.sh --bare " + kImages + "/demo_bare.elf </dev/null", &rc);
  ASSERT_EQ(rc, 0) << out;  // QEMU shut down by the guest's `ta 0`, not by the timeout
  EXPECT_NE(out.find("leon2: exit 000"), std::string::npos) << out;
  expect_matches_host(out);
}

std::string read_file(const std::string &path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> call_lines(const std::string &text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("call ", 0) == 0) v.push_back(line.substr(line.find(' ', 5)));  // drop the index
  return v;
}

std::uint64_t total_of(const std::string &counts) { return std::strtoull(counts.c_str(), nullptr, 10); }

TEST(Leon2Qemu, PluginCountsAreDeterministic) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  const std::string a = testing::TempDir() + "leon2_icount_a.txt", b = testing::TempDir() + "leon2_icount_b.txt";
  int rc = -1;
  run(kScripts + "/run.sh --user --count " + a + " " + kImages + "/demo_user.elf >/dev/null", &rc);
  ASSERT_EQ(rc, 0);
  run(kScripts + "/run.sh --user --count " + b + " " + kImages + "/demo_user.elf >/dev/null", &rc);
  ASSERT_EQ(rc, 0);
  const std::string ta = read_file(a), tb = read_file(b);
  EXPECT_EQ(ta, tb);
  const auto calls = call_lines(ta);
  ASSERT_EQ(calls.size(), 3u) << ta;       // empty interval, then two workload calls
  EXPECT_LE(total_of(calls[0]), 8u);        // marker overhead only
  EXPECT_EQ(calls[1], calls[2]);            // same call, same count
  EXPECT_GT(total_of(calls[1]), 1000u);     // 100 RK4 steps and a 6x6 LU are thousands
}

TEST(Leon2Qemu, PluginCountsAgreeInUserModeAndBareMetal) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  REQUIRE_TOOL("qemu-system-sparc", "qemu-system-sparc");
  const std::string u = testing::TempDir() + "leon2_icount_user.txt", m = testing::TempDir() + "leon2_icount_bare.txt";
  int rc = -1;
  run(kScripts + "/run.sh --user --count " + u + " " + kImages + "/demo_user.elf >/dev/null", &rc);
  ASSERT_EQ(rc, 0);
  run("timeout 120 " + kScripts + "/run.sh --bare --count " + m + " " + kImages + "/demo_bare.elf </dev/null >/dev/null", &rc);
  ASSERT_EQ(rc, 0);
  const auto cu = call_lines(read_file(u)), cm = call_lines(read_file(m));
  ASSERT_EQ(cu.size(), 3u);
  EXPECT_EQ(cu, cm);
}

// A child process with its stdin and stdout on pipes.
struct Child {
  pid_t pid = -1;
  int to = -1, from = -1;
  explicit Child(const std::vector<std::string> &argv) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) return;
    pid = fork();
    if (pid == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      close(in[1]);
      close(out[0]);
      std::vector<char *> args;
      for (const auto &a : argv) args.push_back(const_cast<char *>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to = in[1];
    from = out[0];
  }
  bool read_exact(std::uint8_t *p, size_t n) const {
    while (n > 0) {
      const ssize_t got = read(from, p, n);
      if (got <= 0) return false;
      p += got;
      n -= static_cast<size_t>(got);
    }
    return true;
  }
  int finish() {
    close(to);
    int st = 0;
    waitpid(pid, &st, 0);
    close(from);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
};

bool read_reply(const Child &c, std::uint32_t *seq, double *x, double *v) {
  std::uint8_t f[leon2frame::kHeader + leon2frame::kReplyLen];
  if (!c.read_exact(f, sizeof f)) return false;
  if (f[0] != leon2frame::kMagic0 || f[1] != leon2frame::kMagic1 || leon2frame::get_u16(f + 2) != leon2frame::kReplyLen)
    return false;
  *seq = leon2frame::get_u32(f + 4);
  *x = leon2frame::get_f64(f + 8);
  *v = leon2frame::get_f64(f + 16);
  return true;
}

TEST(Leon2Qemu, PipeRoundTripIsBitIdentical) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  Child c({"qemu-sparc", "-cpu", "LEON2", kImages + "/pipe_server.elf"});
  ASSERT_GT(c.pid, 0);
  std::uint32_t seq = 99;
  double x = 1, v = 1;
  ASSERT_TRUE(read_reply(c, &seq, &x, &v));
  EXPECT_EQ(seq, 0u);  // ready message
  for (std::uint32_t k = 1; k <= 200; k++) {
    const leon2demo::Osc s0{0.01 * k, -0.5 + 0.003 * k};
    const int steps = static_cast<int>(k % 50) + 1;
    std::uint8_t req[leon2frame::kHeader + leon2frame::kRequestLen];
    leon2frame::put_header(req, leon2frame::kRequestLen);
    leon2frame::put_u32(req + 4, k);
    leon2frame::put_f64(req + 8, s0.x);
    leon2frame::put_f64(req + 16, s0.v);
    leon2frame::put_u32(req + 24, static_cast<std::uint32_t>(steps));
    ASSERT_EQ(write(c.to, req, sizeof req), static_cast<ssize_t>(sizeof req));
    ASSERT_TRUE(read_reply(c, &seq, &x, &v)) << "no reply to request " << k;
    const leon2demo::Osc h = leon2demo::rk4_oscillator(s0, 2.0, 0.05, 0.01, steps);
    ASSERT_EQ(seq, k);
    ASSERT_EQ(std::memcmp(&x, &h.x, 8), 0) << k << ": " << x << " vs " << h.x;
    ASSERT_EQ(std::memcmp(&v, &h.v, 8), 0) << k << ": " << v << " vs " << h.v;
  }
  EXPECT_EQ(c.finish(), 0);
}

TEST(Leon2Workload, Rk4OscillatorMatchesTheAnalyticSolution) {
  // Undamped x'' = -omega^2 x from x = 1: x(t) = cos(omega t); RK4 global error O(h^4).
  const leon2demo::Osc s = leon2demo::rk4_oscillator(leon2demo::Osc{1.0, 0.0}, 2.0, 0.0, 0.01, 100);
  EXPECT_NEAR(s.x, std::cos(2.0), 1e-8);
  EXPECT_NEAR(s.v, -2.0 * std::sin(2.0), 1e-8);
  // Energy of the undamped oscillator is conserved to the same order.
  EXPECT_NEAR(s.v * s.v + 4.0 * s.x * s.x, 4.0, 1e-7);
}

}  // namespace
