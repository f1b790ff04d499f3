// Performance of the drag tracker (host): one 10 Hz step, the drag-law terms, a new reference.
#include <benchmark/benchmark.h>

#include "closed_loop.hpp"

namespace gnc::guidance::testing {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Setup {
  FlightResult flight = fly_constant_bank(FlightSetup{}, 50.0 * kDeg, 11.3 * kDeg, 23.3 * kDeg);
  msg::ReferenceTrajectory ref = reference_from(flight, 10, 1);    // ~210 samples
  msg::ReferenceTrajectory ref81 = reference_from(flight, 27, 1);  // ~80 samples (OCP grid size)
  GuidanceModel model = guidance_model();
};
const Setup& setup() {
  static const Setup s;
  return s;
}

msg::NavEstimate nav_at(const Sample& s) {
  msg::NavEstimate n;
  n.altitude_m = s.altitude_m;
  n.longitude_rad = s.longitude_rad;
  n.latitude_rad = s.latitude_rad;
  n.velocity_mps = s.velocity_mps;
  n.flight_path_rad = s.flight_path_rad;
  n.heading_rad = s.heading_rad;
  n.energy_jkg = s.energy_jkg;
  n.drag_mps2 = s.drag_mps2;
  return n;
}

void BM_TrackerStep(benchmark::State& state) {
  const Setup& s = setup();
  DragTracker tr(DragTrackerConfig{}, s.model);
  tr.set_reference(s.ref);
  std::vector<msg::NavEstimate> navs;
  for (const Sample& x : s.flight.samples) navs.push_back(nav_at(x));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr.step(navs[i]));
    if (++i == navs.size()) i = 0;
  }
}
BENCHMARK(BM_TrackerStep);

void BM_DragLawTerms(benchmark::State& state) {
  const Setup& s = setup();
  const Sample& x = s.flight.samples[800];
  const ModelSample ms = model_point(s.model, x.altitude_m, x.velocity_mps);
  const DragLawInput in{x.drag_mps2, x.altitude_m, x.velocity_mps, x.flight_path_rad,
                        s.model.planet.mu, s.model.planet.radius};
  for (auto _ : state) benchmark::DoNotOptimize(drag_law_terms(ms.point, in));
}
BENCHMARK(BM_DragLawTerms);

void BM_ModelPointSmoothed(benchmark::State& state) {
  const Setup& s = setup();
  const Sample& x = s.flight.samples[800];
  for (auto _ : state) benchmark::DoNotOptimize(model_point(s.model, x.altitude_m, x.velocity_mps, 5000.0));
}
BENCHMARK(BM_ModelPointSmoothed);

void BM_SetReference81(benchmark::State& state) {
  const Setup& s = setup();
  DragTracker tr(DragTrackerConfig{}, s.model);
  for (auto _ : state) benchmark::DoNotOptimize(tr.set_reference(s.ref81));
}
BENCHMARK(BM_SetReference81);

}  // namespace
}  // namespace gnc::guidance::testing
