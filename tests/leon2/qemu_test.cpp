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
#include "pipe_child.hpp"
#include "sparc_class.h"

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

// A per-process scratch file name (parallel test runs of several build trees share /tmp).
std::string scratch(const std::string &name) {
  return testing::TempDir() + "leon2_" + std::to_string(getpid()) + "_" + name;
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
  const std::string a = scratch("icount_a.txt"), b = scratch("icount_b.txt");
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

// Class counts of a call line ("call N total c0 c1 ..."), in sparc_class order.
std::vector<long long> class_counts(const std::string &line) {
  std::istringstream in(line);
  std::string word;
  long long v = 0;
  in >> word >> v >> v;  // "call", index, total
  std::vector<long long> c;
  while (in >> v) c.push_back(v);
  return c;
}

TEST(Leon2Qemu, PluginCountsAKnownInstructionMix) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  const std::string f = scratch("icount_probe.txt");
  int rc = -1;
  run(kScripts + "/run.sh --user --count " + f + " " + kImages + "/count_probe.elf", &rc);
  ASSERT_EQ(rc, 0);
  const std::string text = read_file(f);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind("call ", 0) == 0) lines.push_back(l);
  ASSERT_EQ(lines.size(), 2u) << text;
  const auto a = class_counts(lines[0]), b = class_counts(lines[1]);
  ASSERT_EQ(a.size(), static_cast<size_t>(SC_COUNT)) << text;
  ASSERT_EQ(b.size(), static_cast<size_t>(SC_COUNT)) << text;
  // 100 more iterations of: faddd fmuld fdivd fsqrtd ld st subcc bne nop.
  long long expect[SC_COUNT] = {};
  expect[SC_FADD] = expect[SC_FMUL] = expect[SC_FDIV_D] = expect[SC_FSQRT_D] = 100;
  expect[SC_LOAD] = expect[SC_STORE] = expect[SC_BRANCH] = 100;
  expect[SC_OTHER] = 200;
  for (int c = 0; c < SC_COUNT; c++) EXPECT_EQ(b[c] - a[c], expect[c]) << sparc_class_names[c];
}

TEST(Leon2Qemu, PluginCountsAgreeInUserModeAndBareMetal) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  REQUIRE_TOOL("qemu-system-sparc", "qemu-system-sparc");
  const std::string u = scratch("icount_user.txt"), m = scratch("icount_bare.txt");
  int rc = -1;
  run(kScripts + "/run.sh --user --count " + u + " " + kImages + "/demo_user.elf >/dev/null", &rc);
  ASSERT_EQ(rc, 0);
  run("timeout 120 " + kScripts + "/run.sh --bare --count " + m + " " + kImages + "/demo_bare.elf </dev/null >/dev/null", &rc);
  ASSERT_EQ(rc, 0);
  const auto cu = call_lines(read_file(u)), cm = call_lines(read_file(m));
  ASSERT_EQ(cu.size(), 3u);
  EXPECT_EQ(cu, cm);
}

// The same RK4 answers over the framed stdin/stdout loop, request after request.
void expect_round_trips(int to, int from, int n) {
  leon2link::Reply r{99, 1.0, 1.0};
  ASSERT_TRUE(leon2link::read_reply(from, &r));
  EXPECT_EQ(r.seq, 0u);  // ready message
  for (std::uint32_t k = 1; k <= static_cast<std::uint32_t>(n); k++) {
    const leon2demo::Osc s0{0.01 * k, -0.5 + 0.003 * k};
    const std::uint32_t steps = k % 50 + 1;
    ASSERT_TRUE(leon2link::send_request(to, k, s0, steps));
    ASSERT_TRUE(leon2link::read_reply(from, &r)) << "no reply to request " << k;
    const leon2demo::Osc h = leon2demo::rk4_oscillator(s0, 2.0, 0.05, 0.01, static_cast<int>(steps));
    ASSERT_EQ(r.seq, k);
    ASSERT_EQ(std::memcmp(&r.x, &h.x, 8), 0) << k << ": " << r.x << " vs " << h.x;
    ASSERT_EQ(std::memcmp(&r.v, &h.v, 8), 0) << k << ": " << r.v << " vs " << h.v;
  }
}

TEST(Leon2Qemu, PipeRoundTripIsBitIdentical) {
  REQUIRE_TOOL("qemu-sparc", "qemu-user");
  leon2link::Child c({"qemu-sparc", "-cpu", "LEON2", kImages + "/pipe_server.elf"});
  ASSERT_TRUE(c.started());
  expect_round_trips(c.to(), c.from(), 200);
  EXPECT_EQ(c.finish(), 0);
}

TEST(Leon2Qemu, UartSocketRoundTripIsBitIdentical) {
  REQUIRE_TOOL("qemu-system-sparc", "qemu-system-sparc");
  leon2link::Listener l;
  ASSERT_GT(l.port(), 0);
  leon2link::Child c({kScripts + "/run.sh", "--bare", "--serial-tcp", std::to_string(l.port()),
                      kImages + "/pipe_server_bare.elf"});
  ASSERT_TRUE(c.started());
  const int s = l.accept_one(60000);
  ASSERT_GE(s, 0) << "QEMU did not connect its UART to 127.0.0.1:" << l.port();
  expect_round_trips(s, s, 50);
  close(s);
  c.terminate();  // the bare-metal server has no end of input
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
