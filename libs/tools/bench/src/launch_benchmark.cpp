#include "gnc/bench/launch_benchmark.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/launch.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/sim/environment_simulation.hpp"

namespace gnc::bench {

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The run of median wall time.
RunCost median(std::vector<RunCost> v) {
  std::sort(v.begin(), v.end(), [](const RunCost& a, const RunCost& b) { return a.wall_s < b.wall_s; });
  return v[v.size() / 2];
}

double cpu_seconds(int who) {
  rusage u{};
  ::getrusage(who, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}
}  // namespace

LaunchBenchmark benchmark_launch(const std::string& scenario_path, int repeat) {
  LaunchBenchmark b;
  b.repeat = repeat;
  const scenario::Scenario s = catalog_cache::load_resolved_scenario(scenario_path, &std::cerr);

  // Truth dynamics (2.15, 2.17 with J2, wind, perturbed tables) at states along a descent.
  const sim::TruthModel m = sim::make_truth_model(s);
  models::StateVector<double> x = sim::entry_state(s);
  const long n = 200000;
  double sink = 0.0;
  const auto t0 = Clock::now();
  for (long i = 0; i < n; ++i) {
    x[models::kH] = 20000.0 + static_cast<double>(i % 1000) * 100.0;
    sink += models::time_rates(m, x, 0.7)[models::kV];
  }
  b.dynamics_evals_per_s = n / seconds_since(t0);
  if (!(sink == sink)) throw std::runtime_error("dynamics benchmark produced NaN");

  // The scenario with DDS-Security on (its own keystore, else ephemeral) and off, whole and
  // stopped after its first tick.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gnc-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  scenario::Scenario secured = s, unsecured = s;
  if (secured.transport.security.mode == scenario::SecurityMode::Off) secured.transport.security = {};
  unsecured.transport.security = {scenario::SecurityMode::Off, ""};
  b.security = secured.transport.security.mode == scenario::SecurityMode::Keystore ? secured.transport.security.keystore : "ephemeral";
  auto write = [&dir](scenario::Scenario x, const std::string& name, bool first_tick) {
    if (first_tick) x.stop.max_time_s = 1.0 / x.simulation.rate_hz;
    const std::filesystem::path p = dir / (name + ".yaml");
    std::ofstream(p) << scenario::dump_scenario(x);
    return p;
  };
  const std::filesystem::path yaml[4] = {write(secured, "secured", false), write(secured, "secured1", true),
                                         write(unsecured, "unsecured", false), write(unsecured, "unsecured1", true)};
  auto distributed = [&dir](const std::filesystem::path& p) {
    std::ostringstream sink_out, sink_err;
    launch::LaunchOptions o;
    o.scenario_path = p.string();
    o.resolve_catalog = catalog_cache::resolve_catalog_file;
    o.out_dir = (dir / "out").string();
    const double cpu0 = cpu_seconds(RUSAGE_CHILDREN);
    const auto t = Clock::now();
    if (launch::launch(o, sink_out, sink_err) != 0) throw std::runtime_error("distributed run failed: " + sink_err.str());
    return RunCost{seconds_since(t), cpu_seconds(RUSAGE_CHILDREN) - cpu0};
  };
  std::vector<RunCost> ip, runs[4];
  for (int r = 0; r < repeat; ++r) {
    const double cpu0 = cpu_seconds(RUSAGE_SELF);
    const auto t = Clock::now();
    b.ticks = launch::run_in_process(s).summary.ticks;
    ip.push_back({seconds_since(t), cpu_seconds(RUSAGE_SELF) - cpu0});
    for (int k = 0; k < 4; ++k) runs[k].push_back(distributed(yaml[k]));
  }
  std::filesystem::remove_all(dir);
  b.in_process = median(ip);
  b.secured = {median(runs[0]), median(runs[1])};
  b.unsecured = {median(runs[2]), median(runs[3])};
  b.secured_ratio = b.secured.whole.wall_s / b.in_process.wall_s;
  b.unsecured_ratio = b.unsecured.whole.wall_s / b.in_process.wall_s;
  return b;
}

double DistributedCost::per_tick_wall_ms(unsigned ticks) const {
  return ticks > 1 ? 1e3 * (whole.wall_s - first_tick.wall_s) / (ticks - 1) : 0.0;
}
double DistributedCost::per_tick_cpu_ms(unsigned ticks) const {
  return ticks > 1 ? 1e3 * (whole.cpu_s - first_tick.cpu_s) / (ticks - 1) : 0.0;
}

std::string to_text(const LaunchBenchmark& b) {
  char buf[2048];
  auto line = [&b](const char* name, const DistributedCost& c) {
    char l[256];
    std::snprintf(l, sizeof l, "%-26s %7.3f s %7.3f s %10.3f s %7.3f s %9.3f ms %7.3f ms\n", name, c.whole.wall_s,
                  c.whole.cpu_s, c.first_tick.wall_s, c.first_tick.cpu_s, c.per_tick_wall_ms(b.ticks),
                  c.per_tick_cpu_ms(b.ticks));
    return std::string(l);
  };
  const std::string secured = "secured (" + b.security + ")";
  std::snprintf(buf, sizeof buf,
                "dynamics evaluations       %.3g per s\n"
                "scenario                   %u ticks; medians of %d runs of each kind, interleaved\n"
                "                           whole run (wall, cpu)   first tick only (wall, cpu)   per tick (wall, cpu)\n"
                "%-26s %7.3f s %7.3f s %21s %9.3f ms %7.3f ms\n"
                "%s%s"
                "secured / in-process       %.2f\n"
                "unsecured / in-process     %.2f\n",
                b.dynamics_evals_per_s, b.ticks, b.repeat, "in process", b.in_process.wall_s, b.in_process.cpu_s, "",
                b.ticks ? 1e3 * b.in_process.wall_s / b.ticks : 0.0, b.ticks ? 1e3 * b.in_process.cpu_s / b.ticks : 0.0,
                line(secured.c_str(), b.secured).c_str(), line("unsecured (off)", b.unsecured).c_str(),
                b.secured_ratio, b.unsecured_ratio);
  return buf;
}

std::string to_json(const LaunchBenchmark& b) {
  auto cost = [](const RunCost& c) { return nlohmann::ordered_json{{"wall_s", c.wall_s}, {"cpu_s", c.cpu_s}}; };
  auto dist = [&](const DistributedCost& c) {
    return nlohmann::ordered_json{{"whole", cost(c.whole)},
                                  {"first_tick", cost(c.first_tick)},
                                  {"per_tick_wall_ms", c.per_tick_wall_ms(b.ticks)},
                                  {"per_tick_cpu_ms", c.per_tick_cpu_ms(b.ticks)}};
  };
  nlohmann::ordered_json j = {{"dynamics_evals_per_s", b.dynamics_evals_per_s},
                              {"ticks", b.ticks},
                              {"in_process", cost(b.in_process)},
                              {"secured", dist(b.secured)},
                              {"unsecured", dist(b.unsecured)},
                              {"secured_ratio", b.secured_ratio},
                              {"unsecured_ratio", b.unsecured_ratio},
                              {"security", b.security},
                              {"repeat", b.repeat}};
  return j.dump(2) + "\n";
}

}  // namespace gnc::bench
