#include "gnc/bench/launch_benchmark.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/launch.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/sim/environment_simulation.hpp"

namespace gnc::bench {

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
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

  std::vector<double> ip, dds;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gnc-bench-" + std::to_string(::getpid()));
  std::ostringstream sink_out, sink_err;
  for (int r = 0; r < repeat; ++r) {
    auto t = Clock::now();
    launch::run_in_process(s);
    ip.push_back(seconds_since(t));
    t = Clock::now();
    launch::LaunchOptions o;
    o.scenario_path = scenario_path;
    o.resolve_catalog = catalog_cache::resolve_catalog_file;
    o.out_dir = dir.string();
    if (launch::launch(o, sink_out, sink_err) != 0) throw std::runtime_error("distributed run failed: " + sink_err.str());
    dds.push_back(seconds_since(t));
  }
  std::filesystem::remove_all(dir);
  b.in_process_wall_s = median(ip);
  b.distributed_wall_s = median(dds);
  b.ratio = b.distributed_wall_s / b.in_process_wall_s;
  return b;
}

std::string to_text(const LaunchBenchmark& b) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "dynamics evaluations     %.3g per s\n"
                "nominal, in process      %.3f s (median of %d)\n"
                "nominal, distributed     %.3f s (median of %d, 4 processes over Fast DDS)\n"
                "distributed / in-process %.2f\n",
                b.dynamics_evals_per_s, b.in_process_wall_s, b.repeat, b.distributed_wall_s, b.repeat, b.ratio);
  return buf;
}

std::string to_json(const LaunchBenchmark& b) {
  nlohmann::ordered_json j = {{"dynamics_evals_per_s", b.dynamics_evals_per_s},
                              {"in_process_wall_s", b.in_process_wall_s},
                              {"distributed_wall_s", b.distributed_wall_s},
                              {"ratio", b.ratio},
                              {"repeat", b.repeat}};
  return j.dump(2) + "\n";
}

}  // namespace gnc::bench
