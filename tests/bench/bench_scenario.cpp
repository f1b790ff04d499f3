// How long validating a scenario takes (every node process does it once at start-up).
#include <benchmark/benchmark.h>

#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/load.hpp"

namespace {

const std::string kNominal = std::string(GNC_SCENARIOS_DIR) + "/mpl_nominal.yaml";

void BM_LoadNominal(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gnc::scenario::load_scenario(kNominal));
}
BENCHMARK(BM_LoadNominal);

void BM_DumpAndParseNominal(benchmark::State& state) {
  const gnc::scenario::Scenario s = gnc::scenario::load_scenario(kNominal);
  for (auto _ : state)
    benchmark::DoNotOptimize(gnc::scenario::parse_scenario(gnc::scenario::dump_scenario(s), "dump.yaml", "."));
}
BENCHMARK(BM_DumpAndParseNominal);

}  // namespace

BENCHMARK_MAIN();
