// Intrusions into secured launches (`gnc launch` of the nominal scenario on a test domain of its
// own): an intruder process on the run's domain, unauthenticated, authenticated by another CA,
// or holding a valid identity of the run's keystore but writing what it is not permitted to
// (or with permissions it signed itself), changes nothing (the trajectory is bit-identical to
// the in-process run) and, where the run can see it, is reported in summary.json and the
// result table. The ephemeral keystore is private while the run lasts and gone after it, also
// after a failed run; a killed launcher's keystore is removed by the next launch. A run with
// transport.security: off says so.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "intruder.hpp"
#include "samples.hpp"

namespace fs = std::filesystem;
using gnc::security::test::Intruder;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// A fresh path of this test process, removed at its exit (whatever a test left there).
fs::path scratch(const std::string& name) {
  struct Made {
    std::vector<fs::path> paths;
    ~Made() {
      for (const fs::path& p : paths) fs::remove_all(p);
    }
  };
  static Made made;
  const fs::path d = fs::temp_directory_path() / ("gnc_intrusion_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  made.paths.push_back(d);
  return d;
}

Result run(const std::string& cmd) {
  const fs::path o = scratch("stdout"), e = scratch("stderr");
  const int st = std::system((cmd + " >" + o.string() + " 2>" + e.string()).c_str());
  Result r{WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
  fs::remove(o);
  fs::remove(e);
  return r;
}

std::string gnc_bin() { return std::string(GNC_BIN_DIR) + "/gnc"; }

// The nominal scenario (all defaults) on test domain d, with more transport keys.
fs::path scenario(const std::string& name, int d, const std::string& transport = "") {
  const fs::path p = scratch(name + ".yaml");
  std::ofstream(p) << "transport:\n  domain_id: " << d << "\n" << transport;
  return p;
}

// `gnc security init` into a fresh folder.
fs::path keystore(const std::string& name) {
  const fs::path d = scratch(name);
  const Result r = run(gnc_bin() + " security init " + d.string());
  EXPECT_EQ(r.code, 0) << r.err;
  return d;
}

const std::string& in_process_trajectory() {
  static const std::string csv = [] {
    const fs::path out = scratch("inproc");
    const Result r = run(gnc_bin() + " launch " + scenario("inproc", 0).string() + " --in-process --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.err;
    const std::string t = slurp(out / "trajectory.csv");
    fs::remove_all(out);
    return t;
  }();
  return csv;
}

struct Launch {
  Result r;
  nlohmann::json summary;
  std::string trajectory;
};

Launch launch(const fs::path& yaml, const std::string& env = "") {
  const fs::path out = scratch("out");
  Launch l;
  l.r = run(env + gnc_bin() + " launch " + yaml.string() + " --out " + out.string());
  if (fs::exists(out / "summary.json")) l.summary = nlohmann::json::parse(slurp(out / "summary.json"));
  l.trajectory = slurp(out / "trajectory.csv");
  fs::remove_all(out);
  return l;
}

// The run completed as in process, bit for bit.
void expect_unchanged(const Launch& l) {
  ASSERT_EQ(l.r.code, 0) << l.r.err;
  EXPECT_EQ(l.trajectory, in_process_trajectory());
  EXPECT_EQ(l.summary["status"], "completed");
}

bool refused(const Launch& l, const nlohmann::json& intruder) {
  for (const auto& p : l.summary["security"]["refused_participants"])
    if (p["guid_prefix"] == intruder["guid_prefix"]) return true;
  return false;
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  ::lstat(p.c_str(), &st);
  return st.st_mode & 0777;
}

std::vector<fs::path> keystores_in(const fs::path& parent) {
  std::vector<fs::path> v;
  for (const fs::directory_entry& e : fs::directory_iterator(parent))
    if (e.path().filename().string().rfind("gnc-keystore-", 0) == 0) v.push_back(e.path());
  return v;
}

// `gnc launch` in the background with XDG_RUNTIME_DIR = parent (where its keystore goes).
pid_t launch_in_background(const fs::path& yaml, const fs::path& parent, const fs::path& out,
                           const std::string& fault = "") {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("XDG_RUNTIME_DIR", parent.c_str(), 1);
    if (!fault.empty()) ::setenv("GNC_FAULT", fault.c_str(), 1);
    const std::string g = gnc_bin();
    ::execl(g.c_str(), g.c_str(), "launch", yaml.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Waits for an ephemeral keystore to appear in parent (at most 30 s).
fs::path await_keystore(const fs::path& parent) {
  for (int i = 0; i < 3000; ++i) {
    const auto v = keystores_in(parent);
    if (!v.empty() && fs::exists(v.front() / "gnc-keystore.json")) return v.front();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {};
}

fs::path private_parent(const std::string& name) {
  const fs::path p = scratch(name);
  fs::create_directories(p);
  fs::permissions(p, fs::perms::owner_all, fs::perm_options::replace);
  return p;
}

}  // namespace

TEST(Intrusion, AnUnauthenticatedIntruderChangesNothingAndIsReported) {
  in_process_trajectory();
  const int d = gnc::dds::test::private_domain();
  Intruder plain(d, {"bank,status,read", "plain"});
  const Launch l = launch(scenario("plain", d));
  const nlohmann::json r = plain.stop();
  expect_unchanged(l);
  EXPECT_EQ(l.summary["security"]["mode"], "ephemeral");
  EXPECT_GT(r["written"].get<int>(), 0) << r.dump();
  EXPECT_EQ(r["matched_readers"].get<int>(), 0) << r.dump();
  EXPECT_EQ(r["read"].get<int>(), 0) << r.dump();  // it read nothing of the run either
  EXPECT_TRUE(refused(l, r)) << l.summary["security"].dump() << r.dump();
  EXPECT_NE(l.r.out.find("intruder   participant " + r["guid_prefix"].get<std::string>()), std::string::npos)
      << l.r.out;
}

TEST(Intrusion, AnIntruderAuthenticatedByAnotherCaChangesNothingAndIsReported) {
  in_process_trajectory();
  const int d = gnc::dds::test::private_domain();
  const fs::path other = keystore("other");
  Intruder foreign(d, {"bank,status,read", "keystore", other.string(), "drag_tracking"});
  const Launch l = launch(scenario("other", d));
  const nlohmann::json r = foreign.stop();
  expect_unchanged(l);
  EXPECT_EQ(r["matched_readers"].get<int>(), 0) << r.dump();
  EXPECT_EQ(r["read"].get<int>(), 0) << r.dump();
  EXPECT_TRUE(refused(l, r)) << l.summary["security"].dump() << r.dump();
  fs::remove_all(other);
}

// A run on a lasting keystore: the navigation identity may not command the bank (its own
// participant refuses the writer), and the replay identity with permissions signed by another
// CA is refused by the run's nodes.
TEST(Intrusion, ValidIdentitiesWriteOnlyWhatTheirPermissionsAllow) {
  in_process_trajectory();
  const int d = gnc::dds::test::private_domain();
  const fs::path run_keys = keystore("run"), other = keystore("forger");
  Intruder nav(d, {"bank", "keystore", run_keys.string(), "navigation"});
  Intruder forged(d, {"bank,status", "forged", run_keys.string(), "replay", other.string()});
  const Launch l = launch(scenario("lasting", d, "  security: " + run_keys.string() + "\n"));
  const nlohmann::json rn = nav.stop(), rf = forged.stop();
  expect_unchanged(l);
  EXPECT_EQ(l.summary["security"]["mode"], "keystore");
  EXPECT_EQ(l.summary["security"]["keystore"], run_keys.string());
  EXPECT_EQ(rn["refused_endpoints"], nlohmann::json::array({"gnc/bank_command"})) << rn.dump();
  EXPECT_FALSE(refused(l, rn));  // a member of the run, kept to its permissions
  EXPECT_GT(rf["written"].get<int>(), 0) << rf.dump();
  EXPECT_EQ(rf["matched_readers"].get<int>(), 0) << rf.dump();
  EXPECT_TRUE(refused(l, rf)) << l.summary["security"].dump() << rf.dump();
  fs::remove_all(run_keys);
  fs::remove_all(other);
}

// A lasting keystore serves several launches, so its identities do not tell one launch from
// another: an intruder holding the run's own drag_tracking identity passes DDS-Security (its
// writers match the nodes' readers) and is permitted to write BankCommand and NodeStatus, and
// the launch identity (docs/topics.md, "Who a node listens to") is what keeps its samples out.
TEST(Intrusion, ARunsOwnKeystoreIdentityWithoutTheLaunchKeyChangesNothingAndIsReported) {
  in_process_trajectory();
  const int d = gnc::dds::test::private_domain();
  const fs::path run_keys = keystore("shared");
  Intruder copy(d, {"bank,status", "keystore", run_keys.string(), "drag_tracking"});
  const Launch l = launch(scenario("shared", d, "  security: " + run_keys.string() + "\n"));
  const nlohmann::json r = copy.stop();
  expect_unchanged(l);
  EXPECT_GT(r["written"].get<int>(), 0) << r.dump();
  EXPECT_GT(r["matched_readers"].get<int>(), 0) << r.dump();  // DDS-Security let it in
  EXPECT_FALSE(refused(l, r));
  std::uint64_t refused_samples = 0;
  for (const auto& p : l.summary["foreign_participants"]) {
    if (p["name"] != "intruder") continue;
    EXPECT_EQ(p["identity"], "no launch identity") << p;
    for (const auto& [node, n] : p["refused"].items()) refused_samples += n.get<std::uint64_t>();
  }
  EXPECT_GT(refused_samples, 0u) << l.summary["foreign_participants"].dump();
  fs::remove_all(run_keys);
}

TEST(Intrusion, TheEphemeralKeystoreIsPrivateAndGoneAfterTheRunAndAfterAFailedOne) {
  const int d = gnc::dds::test::private_domain();
  const fs::path parent = private_parent("xdg"), yaml = scenario("private", d);
  for (const std::string fault : {"", "kill:navigation@300"}) {
    const fs::path out = scratch("private_out");
    const pid_t pid = launch_in_background(yaml, parent, out, fault);
    const fs::path ks = await_keystore(parent);
    ASSERT_FALSE(ks.empty()) << "no keystore appeared";
    EXPECT_EQ(mode_of(ks), 0700u);
    std::size_t files = 0;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(ks)) {
      EXPECT_EQ(mode_of(e.path()), e.is_directory() ? 0700u : 0600u) << e.path();
      files += e.is_regular_file() ? 1 : 0;
    }
    EXPECT_GE(files, 4u + 3u * 4u);  // marker, lock, CA, governance; cert, key, permissions per node
    EXPECT_FALSE(fs::exists(ks / "ca.key.pem"));
    int st = 0;
    ::waitpid(pid, &st, 0);
    EXPECT_EQ(WEXITSTATUS(st), fault.empty() ? 0 : 1) << fault;
    EXPECT_FALSE(fs::exists(ks)) << fault;
    EXPECT_TRUE(keystores_in(parent).empty()) << fault;
    fs::remove_all(out);
  }
  fs::remove_all(parent);
}

// SIGKILL of the launcher: its nodes end (parent-death signal) and its keystore stays (nothing
// can remove it); the next launch removes it, saying so.
TEST(Intrusion, AKilledLaunchersKeystoreIsRemovedByTheNextLaunch) {
  const int d = gnc::dds::test::private_domain();
  const fs::path parent = private_parent("killed"), yaml = scenario("killed", d), out = scratch("killed_out");
  const pid_t pid = launch_in_background(yaml, parent, out);
  const fs::path ks = await_keystore(parent);
  ASSERT_FALSE(ks.empty());
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  EXPECT_TRUE(fs::exists(ks / "gnc-keystore.json"));
  for (int i = 0; i < 500 && run("pgrep -f -- '--domain " + std::to_string(d) + "( |$)'").code == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const Launch next = launch(yaml, "XDG_RUNTIME_DIR=" + parent.string() + " ");
  EXPECT_EQ(next.r.code, 0) << next.r.err;
  EXPECT_NE(next.r.err.find("removed the keystore a killed launch left: " + ks.string()), std::string::npos)
      << next.r.err;
  EXPECT_FALSE(fs::exists(ks));
  EXPECT_TRUE(keystores_in(parent).empty());
  fs::remove_all(parent);
  fs::remove_all(out);
}

TEST(Intrusion, SecurityOffIsStatedInTheTableAndTheSummary) {
  const int d = gnc::dds::test::private_domain();
  const Launch l = launch(scenario("off", d, "  security: off\n"));
  ASSERT_EQ(l.r.code, 0) << l.r.err;
  EXPECT_NE(l.r.out.find("security   OFF (transport.security: off)"), std::string::npos) << l.r.out;
  EXPECT_EQ(l.summary["security"]["mode"], "off");
  EXPECT_NE(l.summary["security"]["warning"].get<std::string>().find("no authentication"), std::string::npos);
}

TEST(Intrusion, AKeystoreWithoutTheIdentitiesARunNeedsIsBadInput) {
  const int d = gnc::dds::test::private_domain();
  const fs::path narrow = scratch("narrow");
  ASSERT_EQ(run(gnc_bin() + " security init " + narrow.string() + " --domains 0-5").code, 0);
  const fs::path out = scratch("narrow_out");
  const Result r = run(gnc_bin() + " launch " + scenario("narrow", d, "  security: " + narrow.string() + "\n").string() +
                       " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("transport.security: keystore " + narrow.string() + ": serves domains 0..5, not " +
                       std::to_string(d)),
            std::string::npos)
      << r.err;
  const Result missing = run(gnc_bin() + " launch " + scenario("missing", d, "  security: /nonexistent/keys\n").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("transport.security: must be ephemeral, off or a keystore folder; no such folder"),
            std::string::npos)
      << missing.err;
  fs::remove_all(narrow);
  fs::remove_all(out);
}

// The recorder and the replay join a secured run only as an identity permitted to do what they
// would do, checked before they start.
TEST(Intrusion, RecorderAndReplayJoinOnlyWithPermittedIdentities) {
  const int d = gnc::dds::test::private_domain();
  const fs::path keys = keystore("join_keys"), dir = scratch("join_out");
  fs::create_directories(dir);
  const Result record = run(gnc_bin() + " record --domain " + std::to_string(d) + " --keystore " + keys.string() +
                            " --identity navigation --out " + (dir / "x.mcap").string());
  EXPECT_EQ(record.code, 2) << record.err;
  EXPECT_NE(record.err.find("identity 'navigation' may not subscribe to gnc/tick"), std::string::npos) << record.err;
  EXPECT_FALSE(fs::exists(dir / "x.mcap"));
  const Result flown = run(gnc_bin() + " launch " + scenario("join", d).string() + " --in-process --out " +
                           dir.string() + " --record " + (dir / "run.mcap").string());
  ASSERT_EQ(flown.code, 0) << flown.err;
  const Result replay = run(gnc_bin() + " replay " + (dir / "run.mcap").string() + " --domain " + std::to_string(d) +
                            " --keystore " + keys.string() + " --identity recorder --rate 0");
  EXPECT_EQ(replay.code, 2) << replay.err;
  EXPECT_NE(replay.err.find("identity 'recorder' may not publish gnc/"), std::string::npos) << replay.err;
  const Result as_replay = run(gnc_bin() + " replay " + (dir / "run.mcap").string() + " --domain " +
                               std::to_string(d) + " --keystore " + keys.string() + " --rate 0 --topics gnc/tick");
  EXPECT_EQ(as_replay.code, 0) << as_replay.err;  // the replay identity may
}
