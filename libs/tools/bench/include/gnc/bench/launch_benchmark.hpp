// `gnc bench launch [SCENARIO] [--repeat N] [--json]`: dynamics evaluations per second of the
// truth model, and the wall and CPU time of the scenario in process, distributed with
// DDS-Security (the scenario's keystore, else an ephemeral one) and distributed without
// (transport.security off): medians of N runs of each kind, interleaved in one invocation, with
// the ratios to in-process. Each distributed kind is also run stopped after its first tick
// (stop.max_time_s = one step), which gives its fixed cost (process start, participant creation,
// discovery and DDS-Security handshakes, shutdown) and, by difference, its cost per tick.
#pragma once

#include <ostream>
#include <string>

namespace gnc::bench {

struct RunCost {
  double wall_s = 0.0;
  double cpu_s = 0.0;  // user + system, of this process (in process) or of the node processes
};

struct DistributedCost {
  RunCost whole;       // the scenario
  RunCost first_tick;  // the scenario stopped after its first tick: start-up and shutdown
  double per_tick_wall_ms(unsigned ticks) const;
  double per_tick_cpu_ms(unsigned ticks) const;
};

struct LaunchBenchmark {
  double dynamics_evals_per_s = 0.0;
  unsigned ticks = 0;  // of the scenario's run
  RunCost in_process;
  DistributedCost secured;    // DDS-Security on
  DistributedCost unsecured;  // transport.security off
  double secured_ratio = 0.0;    // secured / in-process wall time
  double unsecured_ratio = 0.0;  // unsecured / in-process wall time
  std::string security;          // what "secured" used: "ephemeral" or the keystore folder
  int repeat = 0;
};

LaunchBenchmark benchmark_launch(const std::string& scenario_path, int repeat);
std::string to_text(const LaunchBenchmark& b);
std::string to_json(const LaunchBenchmark& b);

}  // namespace gnc::bench
