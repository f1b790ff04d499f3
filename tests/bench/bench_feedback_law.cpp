// Theta (Algorithm 3) on the rocket-car catalog: one update with 15 corrector iterations, the
// nearest search alone, and decoding the catalog.
#include <benchmark/benchmark.h>

#include "gnc/feedback_analysis/rocket_car_catalog.hpp"
#include "gnc/feedback_law/nearest_reference.hpp"
#include "gnc/feedback_law/theta.hpp"

namespace {

const gnc::feedback_law::Catalog& catalog() {
  static const gnc::feedback_law::Catalog c = gnc::feedback_analysis::rocket_car_catalog();
  return c;
}

void BM_ThetaUpdate15(benchmark::State& state) {
  const auto& c = catalog();
  const auto g = gnc::feedback_analysis::rocket_car_constraints(c);
  gnc::feedback_law::ThetaOptions o;
  o.realtime.tolerance = 0.0;
  o.realtime.check_contraction = false;
  o.realtime.check_defects = false;
  o.realtime.max_iterations = 16;
  gnc::feedback_law::Theta theta(c, g, o);
  Eigen::VectorXd p = c.dense_p.col(6);
  p[2] += 1e-3;
  for (auto _ : state) benchmark::DoNotOptimize(theta.update(p).z().data());
}
BENCHMARK(BM_ThetaUpdate15)->Unit(benchmark::kMicrosecond);

void BM_NearestSearch(benchmark::State& state) {
  const auto& c = catalog();
  const gnc::feedback_law::NearestSearch search(c);
  Eigen::VectorXd p = c.dense_p.col(6);
  p[2] += 1e-3;
  for (auto _ : state) benchmark::DoNotOptimize(search.find(p.data()).dense);
}
BENCHMARK(BM_NearestSearch);

void BM_DecodeCatalog(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes = gnc::feedback_law::encode(catalog());
  gnc::feedback_law::Catalog out;
  for (auto _ : state) benchmark::DoNotOptimize(gnc::feedback_law::decode(bytes.data(), bytes.size(), out).ok());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes.size()));
}
BENCHMARK(BM_DecodeCatalog)->Unit(benchmark::kMicrosecond);

}  // namespace
