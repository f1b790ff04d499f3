// The online update on the LEON2 guest (scenarios/mpl_leon2_two_dof.yaml): the bridge in place
// of the trajectory-update and drag-tracking nodes, against the native two-DOF run of the same
// scenario (mpl_two_dof's guidance on the host):
//  - native guest (host build of the guest over pipes): bit-identical trajectory, the same
//    references (seq, computed/valid ticks, verdict, reason, samples) published;
//  - user mode (qemu-sparc -cpu LEON2): terminal state within 1e-6 relative, the same
//    accepted/rejected sequence and the same references flown;
//  - real time: an update later than its slot is counted, published rejected and never flown;
//  - a guest that stops answering ends the run naming the update, or with
//    on_guest_loss: keep_last_trajectory the run goes on with the last valid trajectory;
//  - bare metal through gnc launch (catalog with the image): terminal state within 1e-6;
//  - the predictor-corrector (mpl_predictor_corrector) and the hybrid (mpl_hybrid) on the guest:
//    native guest bit-identical, user mode within 1e-6.
// The catalog is the scenario's `auto` catalog (prepared on first use and cached, as for
// tests/runtime/nodes two_dof_run_test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bridge_test_support.hpp"

#include "gnc/bridge/bridge_factory.hpp"
#include "gnc/bridge/bridge_node.hpp"
#include "gnc/bus/in_process_bus.hpp"
#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/launch/launch.hpp"
#include "gnc/launch/process_roles.hpp"
#include "gnc/nodes/environment_node.hpp"
#include "gnc/nodes/node_factory.hpp"
#include "gnc/nodes/run_log.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/load.hpp"

using namespace gnc;

namespace {

using leon2_test::Env;
using leon2_test::native_guest;
using leon2_test::on_path;
using leon2_test::rel;
using leon2_test::terminal_difference;

const std::string kRoot = GNC_SOURCE_DIR;
const std::string kBin = GNC_BIN_DIR;

struct LoopRun {
  nodes::RunSummary summary;
  std::string csv;
  std::vector<msg::ReferenceTrajectory> references;  // as published, in order
  nlohmann::json link;                              // the bridge's LinkStats (leon2 only)
};

// As launch::run_in_process, also collecting every published reference.
LoopRun run(const scenario::Scenario& s) {
  bus::InProcessBus bus;
  LoopRun r;
  bus.subscribe(msg::Topic::ReferenceTrajectory,
                [&](const msg::Message& m) { r.references.push_back(std::get<msg::ReferenceTrajectory>(m)); });
  std::vector<std::unique_ptr<nodes::Node>> all;
  const bool leon2 = s.guidance.target == scenario::GuidanceTarget::Leon2Qemu;
  for (const auto& p : launch::launch_processes(s))
    all.push_back(leon2 && p.first == msg::NodeId::DragTracking ? bridge::make_bridge_node(s, bus, "")
                                                                : nodes::make_node(p.first, s, bus));
  for (const auto& n : all) n->start();
  bus.run();
  const auto& env = static_cast<const nodes::EnvironmentNode&>(*all.front());
  if (!env.finished()) throw std::runtime_error("stalled: environment waits for " + env.waiting_for());
  r.summary = env.summary();
  r.csv = env.log().csv();
  for (const auto& n : all)
    if (const auto* b = dynamic_cast<const bridge::BridgeNode*>(n.get())) r.link = nlohmann::json::parse(to_json(b->stats()));
  return r;
}

scenario::Scenario leon2_two_dof() {
  return catalog_cache::load_resolved_scenario(kRoot + "/scenarios/mpl_leon2_two_dof.yaml", &std::cerr);
}

const LoopRun& native_run() {
  static const LoopRun r = [] {
    scenario::Scenario s = leon2_two_dof();
    s.guidance.target = scenario::GuidanceTarget::Native;
    return run(s);
  }();
  return r;
}

// The references' identity and verdicts must agree one for one.
void expect_same_sequence(const std::vector<msg::ReferenceTrajectory>& got,
                          const std::vector<msg::ReferenceTrajectory>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].seq, want[i].seq) << i;
    EXPECT_EQ(got[i].computed_tick, want[i].computed_tick) << i;
    EXPECT_EQ(got[i].valid_from_tick, want[i].valid_from_tick) << i;
    EXPECT_EQ(got[i].valid, want[i].valid) << i;
    EXPECT_EQ(got[i].reason, want[i].reason) << i;
    EXPECT_EQ(got[i].source, want[i].source) << i;
    EXPECT_EQ(got[i].energy_jkg.size(), want[i].energy_jkg.size()) << i;
  }
}

}  // namespace

TEST(GuestUpdate, NativeGuestIsBitIdenticalToTheNativeNodes) {
  Env link("GNC_LEON2_LINK", native_guest());
  const LoopRun r = run(leon2_two_dof());
  const LoopRun& n = native_run();
  ASSERT_GT(n.references.size(), 10u);  // the nominal and one per 10 s
  expect_same_sequence(r.references, n.references);
  for (std::size_t i = 0; i < r.references.size(); ++i) {
    EXPECT_EQ(r.references[i].drag_mps2, n.references[i].drag_mps2) << i;
    EXPECT_EQ(r.references[i].longitude_rad, n.references[i].longitude_rad) << i;
    EXPECT_EQ(r.references[i].iterations, n.references[i].iterations) << i;
  }
  EXPECT_EQ(r.csv, n.csv);
  EXPECT_EQ(r.summary.references, n.summary.references);
  EXPECT_EQ(r.summary.references_flown, n.summary.references_flown);
  EXPECT_EQ(r.link["updates"].get<std::size_t>(), n.references.size() - 1);
  EXPECT_EQ(r.link["catalog_source"], "link");
  EXPECT_GT(r.link["catalog_bytes"].get<double>(), 1e6);
  EXPECT_EQ(r.link["update_slot_misses"].get<int>(), 0);
}

// guidance.trajectory_update.sensitivity reaches the guest (UpdateSetup): with all three keys
// false the native guest is bit-identical to the native nodes with them false, and both differ
// from the run with the defaults.
TEST(GuestUpdate, SensitivityKeysReachTheGuest) {
  Env link("GNC_LEON2_LINK", native_guest());
  scenario::Scenario s = leon2_two_dof();
  s.guidance.trajectory_update.sensitivity = {false, false, false};
  scenario::Scenario native = s;
  native.guidance.target = scenario::GuidanceTarget::Native;
  const LoopRun r = run(s);
  const LoopRun n = run(native);
  expect_same_sequence(r.references, n.references);
  EXPECT_EQ(r.csv, n.csv);
  EXPECT_NE(r.csv, native_run().csv);
}

// The predictor-corrector on the guest (trajectory-update mode predictor_corrector, and the
// hybrid's fallback): scenarios/mpl_predictor_corrector.yaml and mpl_hybrid.yaml with
// guidance.target leon2-qemu, against the same scenario on the native nodes.
namespace {
scenario::Scenario on_the_guest(const std::string& file) {
  scenario::Scenario s = catalog_cache::load_resolved_scenario(kRoot + "/scenarios/" + file, &std::cerr);
  s.guidance.target = scenario::GuidanceTarget::Leon2Qemu;
  return s;
}

LoopRun native_of(scenario::Scenario s) {
  s.guidance.target = scenario::GuidanceTarget::Native;
  return run(s);
}

// The native guest (host build of the guest program over pipes) runs the native node's classes
// on the same inputs: the same references, bit for bit, and the same trajectory.
void expect_bit_identical(const LoopRun& r, const LoopRun& n) {
  expect_same_sequence(r.references, n.references);
  for (std::size_t i = 0; i < r.references.size() && i < n.references.size(); ++i) {
    EXPECT_EQ(r.references[i].drag_mps2, n.references[i].drag_mps2) << i;
    EXPECT_EQ(r.references[i].lod_vertical, n.references[i].lod_vertical) << i;
    EXPECT_EQ(r.references[i].iterations, n.references[i].iterations) << i;
  }
  EXPECT_EQ(r.csv, n.csv);
  EXPECT_EQ(r.summary.references_flown, n.summary.references_flown);
  EXPECT_EQ(r.link["updates"].get<std::size_t>(), n.references.size() - 1);  // every reply after the first
}
}  // namespace

TEST(GuestUpdate, PredictorCorrectorOnTheNativeGuestIsBitIdentical) {
  Env link("GNC_LEON2_LINK", native_guest());
  const scenario::Scenario s = on_the_guest("mpl_predictor_corrector.yaml");
  const LoopRun r = run(s), n = native_of(s);
  ASSERT_GT(n.references.size(), 10u);  // the plan at start and one per 10 s
  for (const msg::ReferenceTrajectory& ref : n.references)
    EXPECT_NE(ref.reason.find("predictor-corrector"), std::string::npos) << ref.reason;
  expect_bit_identical(r, n);
}

// The hybrid on the guest (was refused: the guest ran Theta only): Theta's rejected references
// are followed by the guest's fallback plan, as the native node publishes them.
TEST(GuestUpdate, PredictorCorrectorFallbackRunsOnTheGuest) {
  Env link("GNC_LEON2_LINK", native_guest());
  const scenario::Scenario s = on_the_guest("mpl_hybrid.yaml");
  ASSERT_TRUE(s.guidance.trajectory_update.sensitivity.predictor_corrector_fallback);
  const LoopRun r = run(s), n = native_of(s);
  std::size_t plans = 0;
  for (std::size_t i = 1; i < r.references.size(); ++i)
    if (r.references[i].source == msg::ReferenceSource::Fixed) {
      ++plans;
      EXPECT_EQ(r.references[i - 1].source, msg::ReferenceSource::Sensitivity) << i;
      EXPECT_FALSE(r.references[i - 1].valid) << i;  // only after a rejected Theta update
      EXPECT_EQ(r.references[i].computed_tick, r.references[i - 1].computed_tick) << i;
    }
  EXPECT_GT(plans, 0u);
  expect_bit_identical(r, n);
}

// User mode (qemu-sparc -cpu LEON2): the SPARC build has no fused multiply-add (the host build
// neither: -ffp-contract=off on both) but newlib's libm (exp, tanh, sin, cos, atan2) differs from
// glibc's in the last bits, and the predictor's Levenberg-Marquardt fit, flying 1 s RK4 steps
// through the reversal logic, carries those bits into its plan. Tolerance: the same sequence of
// references (seq, ticks, validity, source) and the terminal state within 1e-6 relative (the
// two-DOF guest test's), with every plan's bank profile within 1e-6 rad.
namespace {
void expect_user_mode_agrees(const char* file, const char* what) {
  if (!on_path("qemu-sparc")) GTEST_SKIP() << "qemu-sparc not found: install the Debian package qemu-user";
  if (!std::filesystem::exists(kBin + "/../leon2/gnc_guest_user.elf")) GTEST_SKIP() << "no guest image (test leon2_guest)";
  Env link("GNC_LEON2_LINK", "user");
  const scenario::Scenario s = on_the_guest(file);
  const LoopRun r = run(s), n = native_of(s);
  ASSERT_EQ(r.references.size(), n.references.size());
  double worst_bank = 0.0;
  for (std::size_t i = 0; i < r.references.size(); ++i) {
    EXPECT_EQ(r.references[i].seq, n.references[i].seq) << i;
    EXPECT_EQ(r.references[i].computed_tick, n.references[i].computed_tick) << i;
    EXPECT_EQ(r.references[i].valid, n.references[i].valid) << i;
    EXPECT_EQ(r.references[i].source, n.references[i].source) << i;
    const auto& a = r.references[i].bank_rad;
    const auto& b = n.references[i].bank_rad;
    if (a.empty() || b.empty()) continue;
    worst_bank = std::max({worst_bank, std::fabs(a.front() - b.front()), std::fabs(a.back() - b.back())});
  }
  EXPECT_LT(worst_bank, 1e-6);
  EXPECT_EQ(r.summary.references_flown, n.summary.references_flown);
  const double d = terminal_difference(r.summary.result, n.summary.result);
  EXPECT_LT(d, 1e-6);
  std::cout << "user mode " << what << ": terminal state max relative difference " << d
            << ", plans' bank ends max difference " << worst_bank << " rad, references " << r.summary.references
            << ", identical trajectory: " << (r.csv == n.csv) << "\n  link " << r.link.dump() << "\n";
}
}  // namespace

TEST(GuestUpdate, PredictorCorrectorInUserModeAgreesWithTheNativeRun) {
  expect_user_mode_agrees("mpl_predictor_corrector.yaml", "predictor-corrector");
}

TEST(GuestUpdate, HybridInUserModeAgreesWithTheNativeRun) { expect_user_mode_agrees("mpl_hybrid.yaml", "hybrid"); }

TEST(GuestUpdate, UserModeAgreesWithTheNativeRun) {
  if (!on_path("qemu-sparc")) GTEST_SKIP() << "qemu-sparc not found: install the Debian package qemu-user";
  if (!std::filesystem::exists(kBin + "/../leon2/gnc_guest_user.elf")) GTEST_SKIP() << "no guest image (test leon2_guest)";
  Env link("GNC_LEON2_LINK", "user");
  const LoopRun r = run(leon2_two_dof());
  const LoopRun& n = native_run();
  expect_same_sequence(r.references, n.references);
  EXPECT_EQ(r.summary.references_flown, n.summary.references_flown);
  const double d = terminal_difference(r.summary.result, n.summary.result);
  EXPECT_LT(d, 1e-6);
  EXPECT_GT(r.link["guest_heap_bytes_catalog"].get<double>(), 0.9 * r.link["catalog_bytes"].get<double>());
  std::cout << "user mode two-DOF: terminal state max relative difference " << d << ", references "
            << r.summary.references << " (flown " << r.summary.references_flown << "), identical trajectory: "
            << (r.csv == n.csv) << "\n  link " << r.link.dump() << "\n";
}

// Real time with a slot far shorter than any update (factor 1e7): every update misses its slot,
// is published rejected with the reason, and is never flown (the tracker keeps the nominal).
TEST(GuestUpdate, RealTimeUpdateSlotMissesAreCountedAndNeverFlown) {
  Env link("GNC_LEON2_LINK", native_guest());
  scenario::Scenario s = leon2_two_dof();
  s.simulation.realtime_factor = 1e7;
  s.stop.max_time_s = 45.0;
  const LoopRun r = run(s);
  ASSERT_EQ(r.references.size(), 5u);  // nominal, then ticks 100, 200, 300, 400
  EXPECT_TRUE(r.references[0].valid);
  for (std::size_t i = 1; i < r.references.size(); ++i) {
    EXPECT_FALSE(r.references[i].valid) << i;
    EXPECT_EQ(r.references[i].reason.rfind("missed its slot", 0), 0u) << r.references[i].reason;
  }
  EXPECT_EQ(r.link["update_slot_misses"].get<int>(), 4);
  EXPECT_EQ(r.link["updates"].get<int>(), 4);
  EXPECT_NEAR(r.link["update_slot_ms"].get<double>(), 1e-5, 1e-12);  // one tick (latency 0.1 s)
  EXPECT_LE(r.summary.references_flown, 1u);  // at most the nominal (the held commands may carry none)
}

TEST(GuestUpdate, SilentGuestEndsTheRunNamingTheUpdate) {
  Env link("GNC_LEON2_LINK", native_guest());
  Env stop("GNC_LEON2_STOP_AT", "300");
  scenario::Scenario s = leon2_two_dof();
  s.transport.timeout_s = 1.0;
  try {
    run(s);
    FAIL() << "the run went on without the guest";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("UpdateReply of tick 300"), std::string::npos) << e.what();
  }
}

// keep_last_trajectory: the run completes; up to the loss it equals the native run, the
// references computed before it are the native ones, and none is published after it.
TEST(GuestUpdate, LostGuestDegradesToTheLastValidTrajectory) {
  Env link("GNC_LEON2_LINK", native_guest());
  Env stop("GNC_LEON2_STOP_AT", "305");
  scenario::Scenario s = leon2_two_dof();
  s.transport.timeout_s = 1.0;
  s.guidance.leon2.on_guest_loss = scenario::GuestLoss::KeepLastTrajectory;
  const LoopRun r = run(s);
  EXPECT_EQ(r.summary.result.status, msg::RunStatus::Completed);
  EXPECT_EQ(r.link["guest_lost_at_tick"].get<int>(), 305);
  EXPECT_NE(r.link["guest_lost_reason"].get<std::string>().find("StepReply of tick 305"), std::string::npos);
  const LoopRun& n = native_run();
  ASSERT_EQ(r.references.size(), 4u);  // nominal, ticks 100, 200, 300
  expect_same_sequence(r.references, std::vector<msg::ReferenceTrajectory>(n.references.begin(), n.references.begin() + 4));
  // Rows of ticks 0..304 are the native run's.
  std::istringstream a(r.csv), b(n.csv);
  std::string la, lb;
  for (int i = 0; i <= 305; ++i) {
    ASSERT_TRUE(std::getline(a, la) && std::getline(b, lb));
    EXPECT_EQ(la, lb) << i;
  }
  EXPECT_LT(r.summary.result.velocity_mps, 1000.0);  // it flew on to the target energy
}

// Bare metal through gnc launch (DDS processes, qemu-system-sparc, the catalog put into guest RAM
// by QEMU's loader): terminal state within 1e-6 of the native run, the same number of references
// and references flown (about 20 s).
TEST(GuestUpdate, BareMetalLaunchAgreesWithTheNativeRun) {
  if (!on_path("qemu-system-sparc")) GTEST_SKIP() << "qemu-system-sparc not found: install the Debian package qemu-system-sparc";
  if (!std::filesystem::exists(kBin + "/../leon2/gnc_guest_bare.elf")) GTEST_SKIP() << "no guest image (test leon2_guest)";
  const std::string out = std::filesystem::temp_directory_path() / ("gnc_leon2_two_dof_" + std::to_string(::getpid()));
  launch::LaunchOptions o;
  o.scenario_path = kRoot + "/scenarios/mpl_leon2_two_dof.yaml";
  o.resolve_catalog = catalog_cache::resolve_catalog_file;
  o.out_dir = out;
  o.bin_dir = kBin;
  std::ostringstream so, se;
  ASSERT_EQ(launch::launch(o, so, se), 0) << so.str() << se.str();
  std::ifstream f(out + "/summary.json");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const nlohmann::json j = nlohmann::json::parse(text);
  const LoopRun& n = native_run();
  const double d = terminal_difference(nodes::parse_summary_json(text).result, n.summary.result);
  EXPECT_LT(d, 1e-6);
  EXPECT_EQ(j["guidance"]["references"].get<unsigned>(), n.summary.references);
  EXPECT_EQ(j["guidance"]["references_flown"].get<unsigned>(), n.summary.references_flown);
  EXPECT_EQ(j["leon2_link"]["catalog_source"], "memory");
  EXPECT_EQ(j["leon2_link"]["updates"].get<std::size_t>(), n.references.size() - 1);
  std::cout << "bare metal two-DOF: terminal state max relative difference " << d << "\n  link "
            << j["leon2_link"].dump() << "\n";
  std::filesystem::remove_all(out);
}

// The key of the degraded mode: parsed, dumped and compared; a bad value names file, line and key.
TEST(GuestUpdate, OnGuestLossKey) {
  const std::string yaml = "guidance:\n  target: leon2-qemu\n  leon2:\n    on_guest_loss: keep_last_trajectory\n";
  const scenario::Scenario s = scenario::parse_scenario(yaml, "t.yaml", ".");
  EXPECT_EQ(s.guidance.leon2.on_guest_loss, scenario::GuestLoss::KeepLastTrajectory);
  EXPECT_EQ(scenario::parse_scenario(scenario::dump_scenario(s), "dump.yaml", ".").guidance.leon2.on_guest_loss,
            scenario::GuestLoss::KeepLastTrajectory);
  EXPECT_EQ(scenario::parse_scenario("guidance: {}\n", "t.yaml", ".").guidance.leon2.on_guest_loss,
            scenario::GuestLoss::EndRun);
  try {
    scenario::parse_scenario("guidance:\n  leon2:\n    on_guest_loss: keep_going\n", "t.yaml", ".");
    FAIL() << "a bad value was accepted";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("on_guest_loss"), std::string::npos) << m;
    EXPECT_NE(m.find("keep_last_trajectory"), std::string::npos) << m;
  }
}
