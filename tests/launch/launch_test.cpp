// End to end through the gnc binary: the distributed run and the in-process run of the nominal
// scenario agree bit for bit and meet the acceptance figures; a killed node, a node that
// stops answering and bad input end as documented.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string err;
};

// Runs a shell command; stdout is discarded, stderr captured.
Result run(const std::string& cmd) {
  const fs::path err_file = fs::temp_directory_path() / ("gnc_launch_test_" + std::to_string(::getpid()) + ".err");
  const int st = std::system((cmd + " >/dev/null 2>" + err_file.string()).c_str());
  Result r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream f(err_file);
  r.err.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  fs::remove(err_file);
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::string gnc() { return std::string(GNC_BIN_DIR) + "/gnc"; }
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

}  // namespace

TEST(Launch, DistributedEqualsInProcessAndMeetsTheNominalTargets) {
  const fs::path dds = fresh_dir("dds"), inproc = fresh_dir("inproc");
  const Result a = run(gnc() + " launch " + scenario("mpl_nominal.yaml") + " --out " + dds.string());
  ASSERT_EQ(a.code, 0) << a.err;
  const Result b = run(gnc() + " launch " + scenario("mpl_nominal.yaml") + " --in-process --out " + inproc.string());
  ASSERT_EQ(b.code, 0) << b.err;

  EXPECT_EQ(slurp(dds / "trajectory.csv"), slurp(inproc / "trajectory.csv"));
  nlohmann::json sd = nlohmann::json::parse(slurp(dds / "summary.json"));
  nlohmann::json si = nlohmann::json::parse(slurp(inproc / "summary.json"));
  EXPECT_EQ(sd["transport"], "dds");
  EXPECT_EQ(si["transport"], "in-process");
  ASSERT_EQ(sd["nodes"].size(), 4u);
  std::set<int> pids;
  for (const auto& n : sd["nodes"]) pids.insert(n["pid"].get<int>());
  EXPECT_EQ(pids.size(), 4u);  // four separate processes
  for (int pid : pids) EXPECT_FALSE(process_alive(pid)) << "orphan " << pid;
  for (auto* s : {&sd, &si}) {
    s->erase("transport");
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

TEST(Launch, KilledNodeEndsTheRunNamingIt) {
  const fs::path out = fresh_dir("killed");
  const Result r = run("GNC_FAULT=kill:drag_tracking@400 " + gnc() + " launch " + scenario("mpl_nominal.yaml") +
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

TEST(Launch, NodeThatStopsAnsweringEndsTheRun) {
  const fs::path yaml = scenario_with("stalled", "transport:\n  timeout_s: 2\n");
  const fs::path out = fresh_dir("stalled");
  const Result r = run("GNC_FAULT=stop:navigation@300 " + gnc() + " launch " + yaml.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.err;
  // Whichever starved node times out first names the silent one.
  EXPECT_NE(r.err.find("NavEstimate from navigation"), std::string::npos) << r.err;
  const int domain = domain_in(r.err);
  ASSERT_GE(domain, 0) << r.err;
  const Result ps = run("pgrep -f -- '--domain " + std::to_string(domain) + "( |$)' >&2");
  EXPECT_TRUE(ps.err.empty()) << "still running: " << ps.err;
  fs::remove(yaml);
}

TEST(Launch, BadInputExitsTwoBeforeAnythingStarts) {
  const fs::path yaml = scenario_with("bad", "attitude:\n  max_rate_deg_s: 0\n");
  const fs::path out = fresh_dir("bad");
  const Result r = run(gnc() + " launch " + yaml.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  // One message naming file, line, column and key.
  EXPECT_NE(r.err.find(yaml.string() + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("attitude.max_rate_deg_s"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));  // nothing ran
  const Result missing = run(gnc() + " launch /nonexistent/scenario.yaml");
  EXPECT_EQ(missing.code, 2);
  fs::remove(yaml);
}
