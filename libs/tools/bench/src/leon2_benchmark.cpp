#include "gnc/bench/leon2_benchmark.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "gnc/bridge/guest_image.hpp"
#include "gnc/bridge/guest_session.hpp"
#include "gnc/bridge/tracker_setup.hpp"
#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/nodes/reference_design.hpp"
#include "gnc/nodes/run_scenario.hpp"
#include "leon2_predictor_rows.hpp"
#include "leon2_theta_rows.hpp"
#include "leon2_tools.hpp"

namespace gnc::bench {

namespace {

using detail::run_capture;

// Navigation states along the reference (3 % more drag than the reference: the law acts).
std::vector<msg::NavEstimate> states_along(const msg::ReferenceTrajectory& r, int n, double engage_drag) {
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < r.energy_jkg.size(); ++i)
    if (r.drag_mps2[i] > 2.0 * engage_drag) usable.push_back(i);
  if (usable.empty()) throw std::runtime_error("the reference has no sample above the engage drag");
  std::vector<msg::NavEstimate> v;
  for (int k = 0; k < n; ++k) {
    const std::size_t i = usable[static_cast<std::size_t>(k) * usable.size() / static_cast<std::size_t>(n)];
    msg::NavEstimate e;
    e.tick = static_cast<std::uint32_t>(k + 1);
    e.altitude_m = r.altitude_m[i];
    e.velocity_mps = r.velocity_mps[i];
    e.flight_path_rad = r.flight_path_rad[i];
    e.longitude_rad = r.longitude_rad.empty() ? 0.0 : r.longitude_rad[i];
    e.latitude_rad = r.latitude_rad.empty() ? 0.0 : r.latitude_rad[i];
    e.heading_rad = r.heading_rad.empty() ? 1.7 : r.heading_rad[i];
    e.energy_jkg = r.energy_jkg[i];
    e.drag_mps2 = 1.03 * r.drag_mps2[i];
    e.lift_mps2 = 0.2 * e.drag_mps2;
    v.push_back(e);
  }
  return v;
}

struct GuestCounts {
  double instructions = 0.0, time_us = 0.0;
};

// Mean of the last n intervals of the plugin's file, through the cycle model (cycles.sh).
GuestCounts last_intervals(const std::string& counts_file, int n) {
  const std::vector<std::pair<double, double>> calls = detail::counted_intervals(counts_file);
  if (static_cast<int>(calls.size()) < n)
    throw std::runtime_error(counts_file + ": " + std::to_string(calls.size()) + " intervals, expected at least " +
                             std::to_string(n));
  GuestCounts g;
  for (std::size_t i = calls.size() - static_cast<std::size_t>(n); i < calls.size(); ++i) {
    g.instructions += calls[i].first / n;
    g.time_us += calls[i].second / n;
  }
  return g;
}

}  // namespace

Leon2Benchmark benchmark_leon2(const std::string& scenario_path, const std::string& catalog, int calls, int theta_samples) {
  const scenario::Scenario s = nodes::load_run_scenario(scenario_path);
  const wire::TrackerSetup setup = bridge::make_tracker_setup(s);
  msg::ReferenceTrajectory ref = nodes::design_fixed_reference(s, setup.config).reference;
  ref.seq = 1;
  ref.valid_from_tick = 0;
  const std::vector<msg::NavEstimate> states = states_along(ref, calls, setup.config.engage_drag_mps2);

  Leon2Benchmark b;
  b.calls = calls;
  Leon2BenchRow step;
  step.computation = "Drag-tracking step (guest: frame in, step, frame out)";
  // Host: DragTracker::step alone, mean over repeated passes.
  {
    guidance::DragTracker t(setup.config, nodes::make_guidance_model(s));
    t.set_reference(ref);
    const int passes = 200;
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int p = 0; p < passes; ++p)
      for (const msg::NavEstimate& e : states) sink += t.step(e).bank_cmd_rad;
    step.host_us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                   (passes * static_cast<double>(states.size()));
    if (sink == 12345.678) std::printf(" ");  // keeps the loop
  }
  // Guest: user mode with the instruction-counting plugin; one interval per StepRequest.
  bridge::GuestCommand c = bridge::guest_command(bridge::GuestMode::User);
  bridge::check_guest(c);
  const std::string counts = (std::filesystem::temp_directory_path() / ("gnc_bench_leon2_" + std::to_string(::getpid()) + ".txt")).string();
  c.extra = {"-plugin", detail::icount_plugin_arg(c.image, counts)};
  {
    bridge::GuestSession g(bridge::start_guest(c), 30.0);
    g.handshake(setup);
    g.send(wire::MsgType::Reference, wire::encode(ref));
    wire::StepRequest warm{0, 0.0, 1, states.front()};
    warm.nav.tick = 0;
    g.step(warm);  // loads the reference (set_reference): not part of a step
    for (const msg::NavEstimate& e : states) g.step(wire::StepRequest{e.tick, 0.1 * e.tick, 1, e});
    b.guest = c.image + " under qemu-sparc -cpu LEON2; guest heap " + std::to_string(g.stats().guest.heap_bytes) + " bytes";
    if (!g.link().finish(30.0)) throw std::runtime_error("the guest did not exit at the end of its input");
  }
  const GuestCounts gc = last_intervals(counts, calls);
  std::filesystem::remove(counts);
  step.instructions = gc.instructions;
  step.leon2_ms = gc.time_us / 1000.0;
  step.note = "mpl reference, drag +3 %, " + std::to_string(calls) + " calls";
  if (catalog.empty()) {
    const std::string missing = "not measured: no catalog given (gnc bench leon2 CATALOG)";
    b.rows = {{"Nearest parameter search", -1, -1, -1, 6.0, missing},
              {"Sensitivity interpolation", -1, -1, -1, 350.0, missing},
              {"p-step (5.13b)", -1, -1, -1, 3.0, missing},
              {"q-step (5.15), one iteration", -1, -1, -1, 9.0, missing},
              {"G(z,p), one evaluation", -1, -1, -1, 33.0, missing},
              {"Whole update, 15 corrector iterations", -1, -1, -1, 989.0, missing}};
  } else {
    const detail::ThetaRows t = detail::theta_rows(scenario_path, catalog, theta_samples);
    b.rows = t.rows;
    b.guest += "\n" + t.summary;
  }
  const detail::PredictorRows pc = detail::predictor_rows(s, theta_samples);
  b.rows.insert(b.rows.end(), pc.rows.begin(), pc.rows.end());
  b.guest += "\n" + pc.summary;
  b.rows.push_back(step);
  return b;
}

std::string to_text(const Leon2Benchmark& b) {
  std::ostringstream o;
  auto num = [](double v, int prec) {
    std::ostringstream s;
    if (v < 0) s << "-";
    else s << std::fixed << std::setprecision(prec) << v;
    return s.str();
  };
  o << "LEON2 timing (Table 6.6 layout); estimated time = instruction classes x cycles of "
       "scripts/leon2/cycle-model.txt at 80 MHz (docs/leon2.md)\n";
  o << std::left << std::setw(54) << "computation" << std::right << std::setw(12) << "host us" << std::setw(14)
    << "instructions" << std::setw(14) << "LEON2 ms est" << std::setw(16) << "thesis LEON2 ms" << "  note\n";
  for (const Leon2BenchRow& r : b.rows)
    o << std::left << std::setw(54) << r.computation << std::right << std::setw(12) << num(r.host_us, 2) << std::setw(14)
      << num(r.instructions, 0) << std::setw(14) << num(r.leon2_ms, 3) << std::setw(16) << num(r.thesis_leon2_ms, 0)
      << "  " << r.note << "\n";
  o << "guest: " << b.guest << "\n";
  return o.str();
}

}  // namespace gnc::bench
