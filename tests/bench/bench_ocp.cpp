// gnc_bench_ocp: solve time, sensitivity-computation time and one Algorithm 1 update time for
// the rocket car (Problem 5.19), single shooting (arcs = 1) and full discretisation
// (arcs = lu - 1), at lu = 50, 100, 200 grid points.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "gnc/rocket_car/study.hpp"

using namespace gnc;

namespace {

int arcs_of(const benchmark::State& s) { return s.range(1) ? static_cast<int>(s.range(0)) - 1 : 1; }

const rocket_car::Nominal& nominal(int lu, int arcs) {
  static std::map<std::pair<int, int>, std::unique_ptr<rocket_car::Nominal>> cache;
  auto& slot = cache[{lu, arcs}];
  if (!slot) slot = std::make_unique<rocket_car::Nominal>(rocket_car::solve(lu, arcs, rocket_car::nominal_parameters()));
  return *slot;
}

void BM_Solve(benchmark::State& s) {
  const int lu = static_cast<int>(s.range(0)), arcs = arcs_of(s);
  const Eigen::VectorXd p = rocket_car::nominal_parameters();
  for (auto _ : s) {
    rocket_car::Nlp nlp(rocket_car::RocketCar{}, rocket_car::layout(lu, arcs), p);
    nlp.set_start_from_controls(Eigen::MatrixXd::Zero(lu, 1), Eigen::Vector2d(p[2], p[3]), p[6]);
    const ocp::NlpSolution sol = ocp::solve(nlp, rocket_car::study_solver_options());
    if (!sol.success) s.SkipWithError(sol.status_name.c_str());
    benchmark::DoNotOptimize(sol.f);
    s.counters["ipopt_iterations"] = sol.iterations;
  }
  s.counters["nz"] = rocket_car::layout(lu, arcs).nz();
}

void BM_Sensitivity(benchmark::State& s) {
  const rocket_car::Nominal& n = nominal(static_cast<int>(s.range(0)), arcs_of(s));
  for (auto _ : s) {
    const ocp::KktPoint k = ocp::kkt_point(n.nlp, n.solution);
    const ocp::SensitivityAnalysis a = ocp::analyse(k);
    benchmark::DoNotOptimize(a.data.dzdp.data());
  }
  s.counters["na"] = n.sensitivity.data.na();
}

void BM_RealtimeUpdate(benchmark::State& s) {
  const rocket_car::Nominal& n = nominal(static_cast<int>(s.range(0)), arcs_of(s));
  Eigen::VectorXd p = rocket_car::nominal_parameters();
  p[rocket_car::kRs] += 0.2;
  p[rocket_car::kVs] += 0.2;
  sensitivity::RealtimeOptions o;
  int iterations = 0;
  for (auto _ : s) {
    const sensitivity::RealtimeResult r = sensitivity::realtime_update(n.sensitivity.data, n.nlp.transcription(), p, o);
    iterations = static_cast<int>(r.history.size());
    benchmark::DoNotOptimize(r.z.data());
  }
  s.counters["alg1_iterations"] = iterations;
}

void grid(benchmark::internal::Benchmark* b) {
  b->ArgNames({"lu", "fd"});
  for (int fd : {0, 1})
    for (int lu : {50, 100, 200}) b->Args({lu, fd});
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_Solve)->Apply(grid);
BENCHMARK(BM_Sensitivity)->Apply(grid);
BENCHMARK(BM_RealtimeUpdate)->Apply(grid);
BENCHMARK_MAIN();
