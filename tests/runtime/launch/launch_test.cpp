// End to end through the gnc binary: the distributed run (secured, the default) and the
// in-process run of the nominal scenario agree bit for bit and meet the acceptance figures; a killed node, a node that
// stops answering and bad input end as documented.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "gnc/dds/domain_lease.hpp"
#include "cli_run.hpp"

namespace fs = std::filesystem;
namespace dds = gnc::dds;

namespace {

using gnc_test::Result;
using gnc_test::run;
using gnc_test::slurp;

std::string gnc_bin() { return std::string(GNC_BIN_DIR) + "/gnc"; }
std::string scenario(const std::string& name) { return std::string(GNC_SOURCE_DIR) + "/scenarios/" + name; }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gnc_launch_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

// A scenario of defaults (= the nominal scenario, docs/scenario.md) plus the given YAML.
fs::path scenario_with(const std::string& name, const std::string& yaml) {
  const fs::path p = fs::temp_directory_path() / ("gnc_launch_test_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(p) << yaml;
  return p;
}

// Fast DDS shared-memory files of a domain's ports (7400 + 250 d ... + 249).
std::set<std::string> shm_files_of_domain(int d) {
  std::set<std::string> out;
  const std::regex port_re("fastrtps_port([0-9]+).*");
  for (const auto& e : fs::directory_iterator("/dev/shm")) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (std::regex_search(n, m, port_re)) {
      const int port = std::stoi(m[1]);
      if (port >= 7400 + 250 * d && port < 7400 + 250 * (d + 1)) out.insert(n);
    }
  }
  return out;
}

int domain_in(const std::string& text) {
  std::smatch m;
  const std::regex re("domain ([0-9]+)");
  return std::regex_search(text, m, re) ? std::stoi(m[1]) : -1;
}

bool process_alive(int pid) { return ::kill(pid, 0) == 0; }

// A command running in the background (sh -c "exec ...", so pid() is the command's own); stdout
// discarded, stderr to a file.
class Background {
 public:
  explicit Background(const std::string& cmd)
      : err_file_(fs::temp_directory_path() / ("gnc_launch_test_bg_" + std::to_string(::getpid()) + "_" +
                                               std::to_string(++count_) + ".err")) {
    const std::string line = "exec " + cmd + " >/dev/null 2>" + err_file_.string();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Background() {
    if (!done_) {
      ::kill(pid_, SIGTERM);
      wait();
    }
    fs::remove(err_file_);
  }
  int pid() const { return pid_; }
  int wait() {
    int st = 0;
    ::waitpid(pid_, &st, 0);
    done_ = true;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  std::string err() const { return slurp(err_file_); }

 private:
  static inline int count_ = 0;
  fs::path err_file_;
  int pid_ = -1;
  bool done_ = false;
};

// The domain whose lease the process holds (the launcher takes it before starting anything),
// or -1 when it holds none within timeout_s.
int leased_domain_of(int pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  do {
    for (int d = dds::kLeaseFirstDomain; d < dds::kLeaseFirstDomain + dds::kLeaseDomainCount; ++d)
      for (const dds::LockHolder& h : dds::lock_holders(dds::lease_lock_path(d)))
        if (h.pid == pid) return d;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (std::chrono::steady_clock::now() < end);
  return -1;
}


// The pids of the processes whose parent is pid (from /proc/<pid>/stat).
std::vector<int> children_of(int pid) {
  std::vector<int> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string n = e.path().filename().string();
    if (n.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = slurp(e.path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    int ppid = 0;
    if (rest >> state >> ppid && ppid == pid) out.push_back(std::stoi(n));
  }
  return out;
}

// The files in /dev/shm a process maps (names only).
std::set<std::string> shm_files_mapped_by(int pid) {
  std::set<std::string> out;
  std::istringstream maps(slurp("/proc/" + std::to_string(pid) + "/maps"));
  std::string line;
  while (std::getline(maps, line)) {
    const std::size_t at = line.find("/dev/shm/");
    if (at != std::string::npos && line.find("(deleted)") == std::string::npos) out.insert(line.substr(at + 9));
  }
  return out;
}

bool shm_exists(const std::string& name) { return fs::exists(fs::path("/dev/shm") / name); }
}  // namespace

TEST(Launch, DistributedEqualsInProcessAndMeetsTheNominalTargets) {
  const fs::path dds = fresh_dir("dds"), inproc = fresh_dir("inproc");
  const Result a = run(gnc_bin() + " launch " + scenario("mpl_nominal.yaml") + " --out " + dds.string());
  ASSERT_EQ(a.code, 0) << a.err;
  const Result b = run(gnc_bin() + " launch " + scenario("mpl_nominal.yaml") + " --in-process --out " + inproc.string());
  ASSERT_EQ(b.code, 0) << b.err;

  EXPECT_EQ(slurp(dds / "trajectory.csv"), slurp(inproc / "trajectory.csv"));
  nlohmann::json sd = nlohmann::json::parse(slurp(dds / "summary.json"));
  nlohmann::json si = nlohmann::json::parse(slurp(inproc / "summary.json"));
  EXPECT_EQ(sd["transport"], "dds");
  EXPECT_EQ(si["transport"], "in-process");
  EXPECT_EQ(sd["security"]["mode"], "ephemeral");  // DDS-Security on by default (docs/security.md)
  EXPECT_FALSE(si.contains("security"));
  ASSERT_EQ(sd["nodes"].size(), 4u);
  std::set<int> pids;
  for (const auto& n : sd["nodes"]) pids.insert(n["pid"].get<int>());
  EXPECT_EQ(pids.size(), 4u);  // four separate processes
  for (int pid : pids) EXPECT_FALSE(process_alive(pid)) << "orphan " << pid;
  for (auto* s : {&sd, &si}) {
    s->erase("transport");
    s->erase("security");
    s->erase("nodes");
  }
  EXPECT_EQ(sd.dump(), si.dump());  // bit-identical numbers (nlohmann prints round-trip digits)

  // Acceptance of the nominal scenario: within 1 km of the target, q <= 0.55 kPa at the stop,
  // peaks inside Table 6.2.
  EXPECT_EQ(sd["status"], "completed");
  EXPECT_LT(sd["miss"]["horizontal_km"].get<double>(), 1.0);
  EXPECT_LE(sd["terminal"]["dynamic_pressure_pa"].get<double>(), 550.0);
  EXPECT_LT(sd["peaks"]["heat_flux_kw_m2"].get<double>(), 1600.0);
  EXPECT_LT(sd["peaks"]["dynamic_pressure_kpa"].get<double>(), 17.0);
  EXPECT_LT(sd["peaks"]["load_factor_g"].get<double>(), 15.0);
  // The CSV carries the truth columns first, then navigation columns.
  const std::string header = slurp(dds / "trajectory.csv").substr(0, 300);
  EXPECT_EQ(header.rfind("time_s,altitude_m,longitude_deg,latitude_deg,velocity_mps,flight_path_deg,heading_deg,"
                         "bank_cmd_deg,bank_deg,drag_mps2,lift_mps2,energy_jkg,heat_flux_kw_m2,dynamic_pressure_pa,"
                         "load_factor_g,nav_",
                         0),
            0u);
}

// stdout of a command.
std::string stdout_of(const std::string& cmd) {
  std::string out;
  if (std::FILE* p = ::popen((cmd + " 2>/dev/null").c_str(), "r")) {
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

// gnc launch prints the parachute limit it judged the stop against: the derived default of
// docs/scenario.md (0.5 rho_nominal(10 km) (500 m/s)^2 = 723 Pa) or the scenario's own number.
TEST(Launch, PrintsTheParachuteLimitItUsed) {
  const fs::path d = fresh_dir("chute_limit");
  const std::string derived =
      stdout_of(gnc_bin() + " launch " + scenario("mpl_nominal.yaml") + " --in-process --out " + (d / "a").string());
  EXPECT_NE(derived.find("limit 723 Pa (0.5 rho_nominal(h_f) (500 m/s)^2, (6.2)): within"), std::string::npos)
      << derived;
  const fs::path given = scenario_with("chute_limit", "target: {max_dynamic_pressure_pa: 400}\n");
  const std::string over = stdout_of(gnc_bin() + " launch " + given.string() + " --in-process --out " + (d / "b").string());
  EXPECT_NE(over.find("limit 400 Pa (target.max_dynamic_pressure_pa): OVER the limit"), std::string::npos) << over;
  fs::remove_all(d);
  fs::remove(given);
}

TEST(Launch, KilledNodeEndsTheRunNamingIt) {
  const fs::path out = fresh_dir("killed");
  const Result r = run("GNC_FAULT=kill:drag_tracking@400 " + gnc_bin() + " launch " + scenario("mpl_nominal.yaml") +
                       " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("node drag_tracking"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("killed by signal 9"), std::string::npos) << r.err;
  const int domain = domain_in(r.err);
  ASSERT_GE(domain, 0) << r.err;
  for (const std::string& f : shm_files_of_domain(domain)) ADD_FAILURE() << "left in /dev/shm: " << f;
  // No orphans: nothing of this launch's domain runs any more.
  const Result ps = run("pgrep -f -- '--domain " + std::to_string(domain) + "( |$)' >&2");
  EXPECT_TRUE(ps.err.empty()) << "still running: " << ps.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// A node that stops answering (SIGSTOP) is named by its silent heartbeat, within
// transport.timeout_s, before the nodes starved behind it give up (they would name themselves).
class StoppedNode : public ::testing::TestWithParam<const char*> {};

TEST_P(StoppedNode, IsNamedWithinTheTimeout) {
  const std::string node = GetParam();
  // 8 s: the start-up of the four processes (the trajectory update designs its reference before
  // it reports Ready) stays within it on a loaded machine.
  const fs::path yaml = scenario_with("stalled_" + node, "transport:\n  timeout_s: 8\n");
  const fs::path out = fresh_dir("stalled_" + node);
  const Result r =
      run("GNC_FAULT=stop:" + node + "@300 " + gnc_bin() + " launch " + yaml.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.err;
  std::smatch m;
  const std::regex failed("run failed \\(dds, domain [0-9]+\\): node ([a-z_]+) \\(pid [0-9]+\\) stopped answering: "
                          "no heartbeat for ([0-9.]+) s \\(the process is stopped\\)");
  ASSERT_TRUE(std::regex_search(r.err, m, failed)) << r.err;
  EXPECT_EQ(m[1], node) << r.err;
  EXPECT_LT(std::stod(m[2]), 8.0) << r.err;  // within transport.timeout_s
  EXPECT_EQ(r.err.find("no input for"), std::string::npos) << r.err;  // no starved node gave up first
  const int domain = domain_in(r.err);
  ASSERT_GE(domain, 0) << r.err;
  const Result ps = run("pgrep -f -- '--domain " + std::to_string(domain) + "( |$)' >&2");
  EXPECT_TRUE(ps.err.empty()) << "still running: " << ps.err;
  fs::remove(yaml);
}

INSTANTIATE_TEST_SUITE_P(Launch, StoppedNode,
                         ::testing::Values("environment", "navigation", "trajectory_update", "drag_tracking"));

TEST(Launch, BadInputExitsTwoBeforeAnythingStarts) {
  const fs::path yaml = scenario_with("bad", "attitude:\n  max_rate_deg_s: 0\n");
  const fs::path out = fresh_dir("bad");
  const Result r = run(gnc_bin() + " launch " + yaml.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  // One message naming file, line, column and key.
  EXPECT_NE(r.err.find(yaml.string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("attitude.max_rate_deg_s"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));  // nothing ran
  const Result missing = run(gnc_bin() + " launch /nonexistent/scenario.yaml");
  EXPECT_EQ(missing.code, 2);
  fs::remove(yaml);
}

TEST(Launch, AFixedDomainIdHeldByAnotherProcessIsRefused) {
  dds::DomainLease held = dds::DomainLease::acquire();  // this test holds a domain
  const fs::path yaml = scenario_with("fixed_held", "transport:\n  domain_id: " + std::to_string(held.domain_id()) + "\n");
  const fs::path out = fresh_dir("fixed_held");
  const Result r = run(gnc_bin() + " launch " + yaml.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(yaml.string() + ": transport.domain_id: DDS domain " + std::to_string(held.domain_id()) +
                       " is leased"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("held by pid " + std::to_string(::getpid()) + " ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gnc_launch_tests"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));  // refused before anything was created or started
  fs::remove(yaml);
}

TEST(Launch, ASecondLaunchOnTheDomainOfARunningOneIsRefusedNamingIt) {
  // A slowed-down run (20 simulated seconds per second) holds its `auto` domain for a while.
  const fs::path slow = scenario_with("first", "simulation:\n  realtime_factor: 20\n");
  const fs::path first_out = fresh_dir("first");
  Background first(gnc_bin() + " launch " + slow.string() + " --out " + first_out.string());
  const int d = leased_domain_of(first.pid(), 20.0);
  ASSERT_GE(d, 0) << first.err();
  const fs::path yaml = scenario_with("second", "transport:\n  domain_id: " + std::to_string(d) + "\n");
  const Result second = run(gnc_bin() + " launch " + yaml.string() + " --out " + fresh_dir("second").string());
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_NE(second.err.find("held by pid " + std::to_string(first.pid()) + " (" + gnc_bin() + " launch " + slow.string()),
            std::string::npos)
      << second.err;
  EXPECT_EQ(first.wait(), 0) << first.err();  // the first run was not disturbed
  fs::remove(slow);
  fs::remove(yaml);
}

// A second process on the run's domain that answers every tick with a forged sample (see
// intruder_main.cpp) changes nothing: the trajectory is bit-identical to the in-process run's,
// and summary.json names the intruder, what it wrote and that its samples were refused. The run
// has transport.security: off, so that the launch identity is all that keeps the intruder out
// (with DDS-Security: tests/runtime/security/intrusion_test.cpp).
class Intruder : public ::testing::TestWithParam<const char*> {};

TEST_P(Intruder, ChangesNothingAndIsReported) {
  const std::string mode = GetParam();
  // Slowed down (40 simulated seconds per second), so that the intruder is in from early on.
  const fs::path yaml = scenario_with("intruded", "simulation:\n  realtime_factor: 40\ntransport:\n  timeout_s: 10\n  security: off\n");
  static const fs::path reference = [&] {
    const fs::path d = fresh_dir("intruded_inproc");
    const Result r = run(gnc_bin() + " launch " + yaml.string() + " --in-process --out " + d.string());
    EXPECT_EQ(r.code, 0) << r.err;
    return d;
  }();
  const fs::path out = fresh_dir("intruded_" + mode);
  Background launch(gnc_bin() + " launch " + yaml.string() + " --out " + out.string());
  const int d = leased_domain_of(launch.pid(), 20.0);
  ASSERT_GE(d, 0) << launch.err();
  Background intruder(std::string(GNC_INTRUDER) + " " + std::to_string(d) + " " + mode + " 60");
  EXPECT_EQ(launch.wait(), 0) << launch.err();
  EXPECT_EQ(intruder.wait(), 0) << intruder.err();  // it took part and forged samples
  EXPECT_EQ(slurp(out / "trajectory.csv"), slurp(reference / "trajectory.csv"));

  nlohmann::json sd = nlohmann::json::parse(slurp(out / "summary.json"));
  nlohmann::json si = nlohmann::json::parse(slurp(reference / "summary.json"));
  const std::string topic = mode == "status" ? "gnc/node_status" : mode == "tick" ? "gnc/tick" : "gnc/bank_command";
  const std::string name = mode == "copycat" ? "gnc-drag_tracking" : "intruder";
  bool reported = false;
  for (const auto& p : sd["foreign_participants"]) {
    if (p["name"] != name) continue;
    reported = true;
    EXPECT_EQ(p["identity"], mode == "copycat" ? "claims to be drag_tracking of this launch, but its MAC does not check"
                                               : "no launch identity")
        << p;
    EXPECT_TRUE(std::set<std::string>(p["writes"].begin(), p["writes"].end()).count(topic)) << p;
    std::uint64_t refused = 0;
    for (const auto& [node, n] : p["refused"].items()) refused += n.get<std::uint64_t>();
    EXPECT_GT(refused, 0u) << p;
  }
  EXPECT_TRUE(reported) << sd["foreign_participants"];
  EXPECT_EQ(si["foreign_participants"], nlohmann::json::array());
  for (auto* s : {&sd, &si})
    for (const char* k : {"transport", "security", "nodes", "foreign_participants"}) s->erase(k);
  EXPECT_EQ(sd.dump(), si.dump());
  fs::remove(yaml);
}

INSTANTIATE_TEST_SUITE_P(Launch, Intruder, ::testing::Values("bank", "status", "tick", "copycat"));

// A launch killed whole (SIGKILL of its nodes and of the launcher) leaves its shared-memory
// files in /dev/shm (nobody is left to remove them); the next launch removes them, and nothing
// a live process holds. The files compared are the killed run's: its domain's ports and what its
// processes mapped when they were killed.
TEST(Launch, SharedMemoryAKilledLaunchLeftIsRemovedByTheNextLaunch) {
  const fs::path yaml = scenario_with("killed_whole", "simulation:\n  realtime_factor: 40\n");
  const fs::path out = fresh_dir("killed_whole");
  std::set<std::string> killed;
  {
    Background launch(gnc_bin() + " launch " + yaml.string() + " --out " + out.string());
    const int d = leased_domain_of(launch.pid(), 20.0);
    ASSERT_GE(d, 0) << launch.err();
    std::vector<int> nodes;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < end && (nodes.size() < 4 || shm_files_of_domain(d).size() < 4)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      nodes = children_of(launch.pid());
    }
    ASSERT_EQ(nodes.size(), 4u) << launch.err();
    std::this_thread::sleep_for(std::chrono::seconds(2));  // the lockstep runs
    killed = shm_files_of_domain(d);
    for (int pid : nodes) {
      const std::set<std::string> m = shm_files_mapped_by(pid);
      killed.insert(m.begin(), m.end());
    }
    for (int pid : nodes) ::kill(pid, SIGKILL);
    ::kill(launch.pid(), SIGKILL);
    launch.wait();
    for (int i = 0; i < 100 && std::any_of(nodes.begin(), nodes.end(), process_alive); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::set<std::string> left;
  for (const std::string& f : killed)
    if (shm_exists(f)) left.insert(f);
  ASSERT_FALSE(left.empty()) << "a launch killed whole should leave shared memory behind";

  const fs::path next = scenario_with("after_killed", "");
  const Result r = run(gnc_bin() + " launch " + next.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("shared-memory files that earlier runs left"), std::string::npos) << r.err;
  for (const std::string& f : left) EXPECT_FALSE(shm_exists(f)) << f << " is still in /dev/shm";
  fs::remove_all(out);
  fs::remove(yaml);
  fs::remove(next);
}
