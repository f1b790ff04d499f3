// The bridge node and the LEON2 guest end to end, against the native drag-tracking node:
//  - native guest (host build of the guest program over pipes): bit-identical run, corrupt
//    frames dropped and counted with the run unchanged, a silent guest ends the run;
//  - user mode (qemu-sparc -cpu LEON2, pipes): terminal state within 1e-6 relative;
//  - bare metal through gnc launch (qemu-system-sparc, UART over loopback TCP, DDS processes):
//    terminal state within 1e-6 relative; missing QEMU and missing image reported (exit 2).
// QEMU tests skip when QEMU or the images (fixture leon2_guest) are missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bridge_test_support.hpp"

#include "gnc/bench/leon2_benchmark.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/launch.hpp"
#include "gnc/nodes/run_log.hpp"
#include "gnc/nodes/run_scenario.hpp"

using namespace gnc;

namespace {

using leon2_test::Env;
using leon2_test::native_guest;
using leon2_test::on_path;
using leon2_test::rel;
using leon2_test::terminal_difference;

const std::string kRoot = GNC_SOURCE_DIR;
const std::string kBin = GNC_BIN_DIR;

scenario::Scenario leon2_scenario() { return nodes::load_run_scenario(kRoot + "/scenarios/mpl_leon2.yaml"); }

const launch::InProcessRun& native_run() {
  static const launch::InProcessRun r = [] {
    scenario::Scenario s = leon2_scenario();
    s.guidance.target = scenario::GuidanceTarget::Native;
    return launch::run_in_process(s);
  }();
  return r;
}

nlohmann::json link_json(const launch::InProcessRun& r) { return nlohmann::json::parse(r.leon2_link_json); }

}  // namespace

TEST(NativeGuest, BitIdenticalToTheDragTrackingNode) {
  Env link("GNC_LEON2_LINK", native_guest());
  const launch::InProcessRun r = launch::run_in_process(leon2_scenario());
  EXPECT_EQ(r.trajectory_csv, native_run().trajectory_csv);
  EXPECT_EQ(r.summary_json, native_run().summary_json);
  const nlohmann::json j = link_json(r);
  EXPECT_EQ(j["steps"].get<int>(), static_cast<int>(r.summary.ticks) + 1);  // ticks 0..ticks
  EXPECT_EQ(j["guest_dropped_bad_crc"].get<int>(), 0);
  EXPECT_EQ(j["host_dropped_bad_crc"].get<int>(), 0);
}

TEST(NativeGuest, CorruptFramesAreDroppedCountedAndChangeNothing) {
  Env link("GNC_LEON2_LINK", native_guest());
  Env corrupt("GNC_LEON2_CORRUPT", "5");
  const launch::InProcessRun r = launch::run_in_process(leon2_scenario());
  EXPECT_EQ(r.trajectory_csv, native_run().trajectory_csv);
  const nlohmann::json j = link_json(r);
  const int injected = j["corrupt_injected"].get<int>();
  EXPECT_GT(injected, 100);
  // Every damaged copy is dropped; rescanning a bad-CRC frame may also meet a byte pair equal to
  // the sync inside its payload (a fake header, dropped as bad length): a few more drops.
  const int dropped = j["guest_dropped_bad_crc"].get<int>() + j["guest_dropped_bad_length"].get<int>();
  EXPECT_GE(dropped, injected);
  EXPECT_LE(dropped, injected + injected / 50);
  EXPECT_EQ(j["guest_dropped_bad_crc"].get<int>(), (injected + 1) / 2);
  EXPECT_EQ(j["guest_malformed"].get<int>(), 0);
}

TEST(NativeGuest, SilentGuestEndsTheRunNamingTheTick) {
  Env link("GNC_LEON2_LINK", native_guest());
  Env stop("GNC_LEON2_STOP_AT", "30");
  scenario::Scenario s = leon2_scenario();
  s.transport.timeout_s = 1.0;  // the bridge waits half of it
  try {
    launch::run_in_process(s);
    FAIL() << "the run went on without the guest";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no answer within 0.5"), std::string::npos) << m;
    EXPECT_NE(m.find("StepReply of tick 30"), std::string::npos) << m;
    EXPECT_NE(m.find("running"), std::string::npos) << m;  // the process state
  }
}

TEST(NativeGuest, GuestThatExitsEndsTheRun) {
  Env link("GNC_LEON2_LINK", "native:/bin/true");
  try {
    launch::run_in_process(leon2_scenario());
    FAIL() << "no guest, but the run went on";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("link closed while waiting for the guest's Ready frame"), std::string::npos)
        << e.what();
  }
}

// Real-time mode with a slot far shorter than any round trip (factor 1e7: 10 ns per tick):
// every reply misses its slot, is counted, and the held command (the initial zero bank) is used.
TEST(NativeGuest, RealTimeSlotMissesAreCountedAndTheHeldCommandUsed) {
  Env link("GNC_LEON2_LINK", native_guest());
  scenario::Scenario s = leon2_scenario();
  s.simulation.realtime_factor = 1e7;
  s.stop.max_time_s = 20.0;
  const launch::InProcessRun r = launch::run_in_process(s);
  const nlohmann::json j = link_json(r);
  EXPECT_EQ(j["slot_misses"].get<int>(), j["steps"].get<int>());
  EXPECT_NEAR(j["slot_ms"].get<double>(), 1e-5, 1e-12);
  std::istringstream csv(r.trajectory_csv);
  std::string header, row;
  std::getline(csv, header);
  const auto col = [&](const std::string& name) {
    std::istringstream h(header);
    std::string c;
    for (int i = 0; std::getline(h, c, ','); ++i)
      if (c == name) return i;
    return -1;
  };
  const int bank = col("bank_cmd_deg");
  ASSERT_GE(bank, 0) << header;
  int rows = 0;
  while (std::getline(csv, row)) {
    std::istringstream l(row);
    std::string v;
    for (int i = 0; i <= bank; ++i) std::getline(l, v, ',');
    EXPECT_EQ(std::stod(v), 0.0) << row;
    ++rows;
  }
  EXPECT_GT(rows, 100);
}

TEST(UserMode, AgreesWithTheNativeRun) {
  if (!on_path("qemu-sparc")) GTEST_SKIP() << "qemu-sparc not found: install the Debian package qemu-user";
  if (!std::filesystem::exists(kBin + "/../leon2/gnc_guest_user.elf")) GTEST_SKIP() << "no guest image (test leon2_guest)";
  Env link("GNC_LEON2_LINK", "user");
  const launch::InProcessRun r = launch::run_in_process(leon2_scenario());
  const double d = terminal_difference(r.summary.result, native_run().summary.result);
  EXPECT_LT(d, 1e-6);
  std::cout << "user mode: terminal state max relative difference " << d << ", ticks " << r.summary.ticks
            << ", wall " << r.summary.wall_s << " s, identical trajectory: " << (r.trajectory_csv == native_run().trajectory_csv)
            << "\n  link " << r.leon2_link_json << "\n";
}

TEST(BareMetal, LaunchAgreesWithTheNativeRun) {
  if (!on_path("qemu-system-sparc")) GTEST_SKIP() << "qemu-system-sparc not found: install the Debian package qemu-system-sparc";
  if (!std::filesystem::exists(kBin + "/../leon2/gnc_guest_bare.elf")) GTEST_SKIP() << "no guest image (test leon2_guest)";
  const std::string out = std::filesystem::temp_directory_path() / ("gnc_leon2_launch_" + std::to_string(::getpid()));
  launch::LaunchOptions o;
  o.scenario_path = kRoot + "/scenarios/mpl_leon2.yaml";
  o.out_dir = out;
  o.bin_dir = kBin;
  std::ostringstream so, se;
  const int rc = launch::launch(o, so, se);
  ASSERT_EQ(rc, 0) << so.str() << se.str();
  std::ifstream f(out + "/summary.json");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const nlohmann::json j = nlohmann::json::parse(text);
  const nodes::RunSummary& n = native_run().summary;
  const msg::RunResult got = nodes::parse_summary_json(text).result;
  const double d = terminal_difference(got, n.result);
  EXPECT_LT(d, 1e-6);
  ASSERT_TRUE(j.contains("leon2_link"));
  EXPECT_EQ(j["leon2_link"]["guest_dropped_bad_crc"].get<int>(), 0);
  EXPECT_GT(j["leon2_link"]["guest_heap_bytes_setup"].get<int>(), 0);
  std::cout << so.str() << "bare metal: terminal state max relative difference " << d << "\n  link "
            << j["leon2_link"].dump() << "\n";
  std::filesystem::remove_all(out);
}

TEST(Launch, MissingQemuIsReportedWithItsPackage) {
  Env path("PATH", "/nonexistent");
  Env dir("GNC_LEON2_IMAGE_DIR", kRoot);  // any folder: the tool is checked first
  launch::LaunchOptions o;
  o.scenario_path = kRoot + "/scenarios/mpl_leon2.yaml";
  std::ostringstream so, se;
  EXPECT_EQ(launch::launch(o, so, se), 2);
  EXPECT_NE(se.str().find("qemu-system-sparc not found: install the Debian package qemu-system-sparc"), std::string::npos)
      << se.str();
}

TEST(Launch, MissingImageSaysHowToBuildIt) {
  Env dir("GNC_LEON2_IMAGE_DIR", "/nonexistent/leon2");
  launch::LaunchOptions o;
  o.scenario_path = kRoot + "/scenarios/mpl_leon2.yaml";
  std::ostringstream so, se;
  EXPECT_EQ(launch::launch(o, so, se), 2);
  EXPECT_NE(se.str().find("LEON2 guest image missing: /nonexistent/leon2/gnc_guest_bare.elf"), std::string::npos) << se.str();
  EXPECT_NE(se.str().find("build the images with scripts/build.sh --leon2"), std::string::npos) << se.str();
}

// gnc bench leon2: the drag-tracking step and the predictor-corrector's re-plan are counted on the
// guest; the cycle model gives at least one cycle per instruction (loads, FP operations cost more)
// at 80 MHz; a re-plan (up to 6 iterations of 3 predicted flights of some 200 RK4 steps each) costs
// far more than a step.
TEST(UserMode, BenchCountsTheDragTrackingStep) {
  if (!on_path("qemu-sparc")) GTEST_SKIP() << "qemu-sparc not found: install the Debian package qemu-user";
  if (!std::filesystem::exists(kBin + "/../leon2/gnc_guest_user.elf")) GTEST_SKIP() << "no guest image (test leon2_guest)";
  const bench::Leon2Benchmark b = bench::benchmark_leon2(kRoot + "/scenarios/mpl_nominal.yaml", "", 5);
  const bench::Leon2BenchRow& step = b.rows.back();
  EXPECT_GT(step.instructions, 1000.0);
  EXPECT_LT(step.instructions, 1e6);
  EXPECT_GT(step.leon2_ms, step.instructions / 80e3);
  EXPECT_LT(step.leon2_ms, 10.0 * step.instructions / 80e3);
  EXPECT_GT(step.host_us, 0.0);
  ASSERT_EQ(b.rows.size(), 9u);
  EXPECT_EQ(b.rows[5].thesis_leon2_ms, 989.0);
  const bench::Leon2BenchRow& plan = b.rows[6];
  EXPECT_NE(plan.computation.find("Predictor-corrector update"), std::string::npos) << plan.computation;
  EXPECT_GT(plan.instructions, 100.0 * step.instructions);
  EXPECT_GT(plan.leon2_ms, plan.instructions / 80e3);
  EXPECT_GT(plan.host_us, 0.0);
  EXPECT_GE(b.rows[7].instructions, plan.instructions);  // the slowest of the re-plans
  std::cout << bench::to_text(b);
}
