// Campaigns that survive what goes wrong: a campaign killed mid-way and run again gives the files
// of an uninterrupted run, a folder of another campaign is refused with the difference named, a
// hung run is ended at --run-timeout and a crashed worker costs its run only, merge refuses an
// incomplete set unless told, and gnc mc status counts done, failed and missing runs.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "gnc/campaign/campaign_cli.hpp"
#include "gnc/campaign/campaign_folder.hpp"
#include "gnc/campaign/case_row.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "gnc/scenario/dump.hpp"

namespace fs = std::filesystem;
namespace gc = gnc::campaign;

namespace {

std::string base_scenario() { return std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_montecarlo.yaml"; }
std::string gnc_program() { return std::string(GNC_BIN_DIR) + "/gnc"; }

fs::path dir(const std::string& name) {
  return fs::temp_directory_path() / ("gnc_campaign_resume_test_" + std::to_string(::getpid()) + "_" + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// Runs gnc with ARGS; its stderr (and stdout) into *output when given.
int run(const std::string& args, std::string* output = nullptr) {
  const fs::path log = dir("log_" + std::to_string(std::rand()));
  const int st = std::system((gnc_program() + " " + args + " >" + log.string() + " 2>&1").c_str());
  if (output) *output = slurp(log);
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

size_t rows_in(const fs::path& d) { return gc::read_campaign_folder(d.string()).rows.size(); }

nlohmann::json stable_summary(const fs::path& p) {
  nlohmann::json j = nlohmann::json::parse(slurp(p));
  j.erase("wall_s");
  return j;
}

// The campaign of these tests: 12 cases, open_loop, histories of the first 4.
const std::string kCampaign = " --cases 12 --modes open_loop --histories 4 --no-plots";

// A run that does not end within any test's limit: an entry steep upwards and fast enough to
// leave Mars (its energy never falls to the stop energy of 1 J/kg, the altitude never to the
// floor), paced at real time up to the largest maximum time (1e5 s of wall clock).
void make_hang(gnc::scenario::Scenario& s) {
  s.entry.velocity_mps = 9000.0;
  s.entry.flight_path_deg = 30.0;
  s.stop.energy_jkg = 1.0;
  s.stop.max_time_s = 1.0e5;
  s.simulation.realtime_factor = 1.0;
}

gc::McOptions options(const fs::path& out, uint64_t cases, int jobs, const std::string& modes, double run_timeout_s) {
  gc::McOptions o;
  o.scenario_path = base_scenario();
  o.cases = cases;
  o.jobs = jobs;
  o.modes = modes;
  o.histories = 4;
  o.plots = false;
  o.out_dir = out.string();
  o.run_timeout_s = run_timeout_s;
  return o;
}

class CampaignResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = dir("reference");
    fs::remove_all(reference_);
    rc_ = run("mc " + base_scenario() + kCampaign + " --jobs 2 --out " + reference_.string());
  }
  static void TearDownTestSuite() { fs::remove_all(reference_); }
  static fs::path reference_;
  static int rc_;
};
fs::path CampaignResume::reference_;
int CampaignResume::rc_ = -1;

void copy_folder(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

}  // namespace

TEST_F(CampaignResume, AKilledCampaignRunAgainGivesTheUninterruptedFiles) {
  ASSERT_EQ(rc_, 0);
  const fs::path d = dir("killed");
  fs::remove_all(d);
  const std::string command = "mc " + base_scenario() + kCampaign + " --jobs 1 --out " + d.string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + gnc_program() + " " + command + " >/dev/null 2>&1").c_str(), nullptr);
    ::_exit(127);
  }
  // Killed (SIGKILL, no clean-up of its own) once three runs are written.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (rows_in(d) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const size_t written = rows_in(d);
  ASSERT_GE(written, 3u);
  ASSERT_LT(written, 12u) << "the campaign ended before it was killed";
  // A kill in the middle of writing a row leaves a line without its end.
  const std::string reference = slurp(reference_ / "cases.csv");
  const std::string next = reference.substr(reference.rfind('\n', reference.size() - 2) + 1);
  std::ofstream(d / "cases.csv", std::ios::app) << next.substr(0, next.size() / 2);
  std::string status_text;
  EXPECT_EQ(run("mc status " + d.string(), &status_text), 3);
  EXPECT_NE(status_text.find(std::to_string(written) + " done"), std::string::npos) << status_text;
  EXPECT_NE(status_text.find(std::to_string(12 - written) + " missing"), std::string::npos) << status_text;
  EXPECT_NE(status_text.find("cut short"), std::string::npos) << status_text;
  // The same command again.
  std::string err;
  ASSERT_EQ(run(command, &err), 0) << err;
  EXPECT_NE(err.find("resuming " + d.string() + ": " + std::to_string(written) + " runs done"), std::string::npos) << err;
  EXPECT_EQ(slurp(d / "cases.csv"), slurp(reference_ / "cases.csv"));
  EXPECT_EQ(slurp(d / "histories.csv"), slurp(reference_ / "histories.csv"));
  EXPECT_EQ(stable_summary(d / "summary.json"), stable_summary(reference_ / "summary.json"));
  EXPECT_EQ(run("mc status " + d.string(), &status_text), 0) << status_text;
  // Once more: nothing left to fly, the same files.
  ASSERT_EQ(run(command, &err), 0) << err;
  EXPECT_NE(err.find("0 runs to fly"), std::string::npos) << err;
  EXPECT_EQ(slurp(d / "cases.csv"), slurp(reference_ / "cases.csv"));
  fs::remove_all(d);
}

TEST_F(CampaignResume, AFolderOfAnotherCampaignIsRefusedWithTheDifferenceNamed) {
  ASSERT_EQ(rc_, 0);
  const fs::path d = dir("other");
  copy_folder(reference_, d);
  const std::string before = slurp(d / "cases.csv");
  std::string err;
  EXPECT_EQ(run("mc " + base_scenario() + kCampaign + " --seed 7 --out " + d.string(), &err), 2);
  EXPECT_NE(err.find(d.string() + ": holds another campaign (seed: 2026 in the folder, 7 here)"), std::string::npos) << err;
  EXPECT_EQ(run("mc " + base_scenario() + " --cases 12 --modes open_loop,fixed_design --out " + d.string(), &err), 2);
  EXPECT_NE(err.find("(modes: open_loop in the folder, open_loop,fixed_design here)"), std::string::npos) << err;
  // Another base scenario: the key that differs is named.
  const fs::path yaml = dir("other.yaml");
  std::string text = slurp(base_scenario());
  text.replace(text.find("drag_noise_mps2: 0.005"), 22, "drag_noise_mps2: 0.006");
  std::ofstream(yaml) << text;
  EXPECT_EQ(run("mc " + yaml.string() + kCampaign + " --out " + d.string(), &err), 2);
  EXPECT_NE(err.find("(scenario: imu.drag_noise_mps2 is 0.005"), std::string::npos) << err;
  // Fewer cases than the folder holds would lose rows: refused too.
  EXPECT_EQ(run("mc " + base_scenario() + " --cases 6 --modes open_loop --histories 4 --out " + d.string(), &err), 2);
  EXPECT_NE(err.find("holds case 6 (open_loop), which --cases 6 does not run"), std::string::npos) << err;
  EXPECT_EQ(slurp(d / "cases.csv"), before);  // nothing touched
  // More cases: the folder's runs are kept, the new case is flown.
  ASSERT_EQ(run("mc " + base_scenario() + " --cases 13 --modes open_loop --histories 4 --no-plots --out " + d.string(), &err), 0)
      << err;
  EXPECT_NE(err.find("1 runs to fly"), std::string::npos) << err;
  EXPECT_EQ(slurp(d / "cases.csv").substr(0, before.size()), before);
  EXPECT_EQ(rows_in(d), 13u);
  fs::remove_all(d);
  fs::remove(yaml);
}

// Done when: a run that hangs is ended at its limit and the campaign finishes.
TEST(CampaignLimits, AHungRunIsEndedAtItsLimitAndTheCampaignFinishes) {
  const fs::path yaml = dir("hang.yaml"), d = dir("hang");
  fs::remove_all(d);
  gnc::scenario::Scenario hang = gnc::nodes::load_run_scenario(base_scenario());
  make_hang(hang);
  std::ofstream(yaml) << gnc::scenario::dump_scenario(hang);
  const auto t0 = std::chrono::steady_clock::now();
  std::string err;
  EXPECT_EQ(run("mc " + yaml.string() + " --cases 2 --modes predictor_corrector --jobs 2 --run-timeout 2 --no-plots --out " +
                    d.string(), &err),
            1)
      << err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(d / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const gc::CaseRow& r : rows) {
    EXPECT_FALSE(r.completed);
    EXPECT_EQ(r.message, "timeout: no result within 2 s (--run-timeout); the run was ended");
  }
  EXPECT_NE(err.find("case 1 (predictor_corrector, seed "), std::string::npos) << err;
  fs::remove_all(d);
  fs::remove(yaml);
}

// Over dds the run is four node processes: ended at the limit with their worker's process group.
TEST(CampaignLimits, AHungDdsRunIsEndedWithItsNodeProcesses) {
  const fs::path d = dir("hang_dds");
  fs::remove_all(d);
  gc::McOptions o = options(d, 1, 1, "predictor_corrector", 3.0);
  o.transport = "dds";
  o.case_hook = [](uint64_t, const std::string&, gnc::scenario::Scenario& s) { make_hang(s); };
  pid_t worker = 0;
  o.run_started = [&worker](uint64_t, const std::string&, pid_t pid) { worker = pid; };
  std::ostringstream out, err;
  EXPECT_EQ(gc::run_mc(o, out, err), 1) << err.str();
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(d / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].message, "timeout: no result within 3 s (--run-timeout); the run was ended");
  ASSERT_GT(worker, 0);
  errno = 0;
  EXPECT_EQ(::kill(-worker, 0), -1);  // no process of the worker's group is left, not even a zombie
  EXPECT_EQ(errno, ESRCH);
  fs::remove_all(d);
}

// One case hangs, the worker of another is killed by a signal: each costs its own run only.
TEST_F(CampaignResume, AHungRunAndACrashedWorkerCostTheirRunsOnly) {
  ASSERT_EQ(rc_, 0);
  const fs::path d = dir("faults");
  fs::remove_all(d);
  gc::McOptions o = options(d, 4, 2, "open_loop", 5.0);  // the other runs well within, even on a loaded machine
  o.case_hook = [](uint64_t k, const std::string&, gnc::scenario::Scenario& s) {
    if (k == 1) make_hang(s);
  };
  o.run_started = [](uint64_t k, const std::string&, pid_t worker) {
    if (k == 2) ::kill(worker, SIGSEGV);
  };
  std::ostringstream out, err;
  EXPECT_EQ(gc::run_mc(o, out, err), 1) << err.str();
  const std::vector<gc::CaseRow> rows = gc::parse_cases_csv(slurp(d / "cases.csv"), "cases.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].message, "timeout: no result within 5 s (--run-timeout); the run was ended");
  EXPECT_EQ(rows[2].message, "crashed: the worker was killed by signal 11 (Segmentation fault) during the run");
  EXPECT_FALSE(rows[1].completed);
  EXPECT_FALSE(rows[2].completed);
  const std::vector<gc::CaseRow> reference = gc::parse_cases_csv(slurp(reference_ / "cases.csv"), "cases.csv");
  EXPECT_EQ(gc::csv_row(rows[0]), gc::csv_row(reference[0]));
  EXPECT_EQ(gc::csv_row(rows[3]), gc::csv_row(reference[3]));
  const nlohmann::json s = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_EQ(s.at("modes").at("open_loop").at("failed"), 2);
  EXPECT_NE(err.str().find("case 2 (open_loop, seed " + std::to_string(rows[2].seed) + ") failed: crashed"),
            std::string::npos) << err.str();
  // Run again without the faults: the two failed runs fly again and the folder equals the
  // uninterrupted campaign's first four cases.
  o.case_hook = nullptr;
  o.run_started = nullptr;
  std::ostringstream out2, err2;
  EXPECT_EQ(gc::run_mc(o, out2, err2), 0) << err2.str();
  EXPECT_NE(err2.str().find("2 runs done; flying 2 failed"), std::string::npos) << err2.str();
  const std::vector<gc::CaseRow> again = gc::parse_cases_csv(slurp(d / "cases.csv"), "cases.csv");
  ASSERT_EQ(again.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(gc::csv_row(again[i]), gc::csv_row(reference[i]));
  fs::remove_all(d);
}

TEST_F(CampaignResume, MergeRefusesAnIncompleteSetUnlessAllowed) {
  ASSERT_EQ(rc_, 0);
  const fs::path s0 = dir("shard0"), s1 = dir("shard1"), m = dir("merged");
  for (const fs::path& p : {s0, s1, m}) fs::remove_all(p);
  ASSERT_EQ(run("mc " + base_scenario() + kCampaign + " --shard 0/2 --jobs 2 --out " + s0.string()), 0);
  std::string out;
  // Shard 1 never ran: its folder does not exist.
  EXPECT_EQ(run("mc merge " + s0.string() + " " + s1.string() + " --out " + m.string(), &out), 2);
  EXPECT_NE(out.find(s1.string() + " holds no campaign"), std::string::npos) << out;
  EXPECT_NE(out.find("6 runs missing (cases 1, 3, 5, 7, 9, 11)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(m / "cases.csv"));
  ASSERT_EQ(run("mc merge " + s0.string() + " " + s1.string() + " --allow-missing --out " + m.string(), &out), 0) << out;
  EXPECT_NE(out.find("incomplete (--allow-missing): 6 runs missing"), std::string::npos) << out;
  const nlohmann::json s = nlohmann::json::parse(slurp(m / "summary.json"));
  ASSERT_EQ(s.at("missing_runs").size(), 6u);
  EXPECT_EQ(s.at("missing_runs").at(0).at("case"), 1);
  EXPECT_EQ(s.at("missing_runs").at(0).at("mode"), "open_loop");
  EXPECT_EQ(s.at("cases"), 6);
  EXPECT_EQ(run("mc status " + m.string(), &out), 3);
  // The merged folder is a campaign folder: the unsharded command flies just the missing runs.
  ASSERT_EQ(run("mc " + base_scenario() + kCampaign + " --jobs 2 --out " + m.string(), &out), 0) << out;
  EXPECT_NE(out.find("6 runs to fly"), std::string::npos) << out;
  EXPECT_EQ(slurp(m / "cases.csv"), slurp(reference_ / "cases.csv"));
  EXPECT_EQ(slurp(m / "histories.csv"), slurp(reference_ / "histories.csv"));
  // A folder of another campaign (other modes) is refused with the difference named.
  ASSERT_EQ(run("mc " + base_scenario() + " --case 1 --modes fixed_design --no-plots --out " + s1.string()), 0);
  EXPECT_EQ(run("mc merge " + s0.string() + " " + s1.string() + " --out " + dir("merged2").string(), &out), 2);
  EXPECT_NE(out.find("holds another campaign than " + s0.string() + " (modes: open_loop in the folder, fixed_design here)"),
            std::string::npos) << out;
  for (const fs::path& p : {s0, s1, m}) fs::remove_all(p);
}

TEST(CampaignStatus, IsRefusedForAFolderWithoutCampaign) {
  std::string out;
  EXPECT_EQ(run("mc status " + dir("nothing").string(), &out), 2);
  EXPECT_NE(out.find("not a campaign folder"), std::string::npos) << out;
}
