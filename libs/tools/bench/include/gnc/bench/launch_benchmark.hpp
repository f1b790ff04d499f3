// `gnc bench launch [SCENARIO] [--repeat N] [--json]`: dynamics evaluations per second of the
// truth model, and the wall time of the scenario in process and distributed (median of N
// runs each, measured in one invocation), with their ratio.
#pragma once

#include <ostream>
#include <string>

namespace gnc::bench {

struct LaunchBenchmark {
  double dynamics_evals_per_s = 0.0;
  double in_process_wall_s = 0.0;
  double distributed_wall_s = 0.0;
  double ratio = 0.0;  // distributed / in-process
  int repeat = 0;
};

LaunchBenchmark benchmark_launch(const std::string& scenario_path, int repeat);
std::string to_text(const LaunchBenchmark& b);
std::string to_json(const LaunchBenchmark& b);

}  // namespace gnc::bench
