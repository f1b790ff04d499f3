// Models benchmarks: evaluations per second of the time-domain equations of motion including
// the atmosphere and aerodynamic spline lookups (double and AD), and of the energy-domain
// equations.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/atmosphere_perturbation.hpp"
#include "gnc/models/autodiff.hpp"
#include "gnc/models/eom_energy.hpp"
#include "gnc/models/eom_time.hpp"

namespace gm = gnc::models;

namespace {

std::vector<gm::StateVector<double>> states() {
  std::mt19937_64 g(42);
  const auto u = [&](double a, double b) {
    return a + (b - a) * (static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0));
  };
  std::vector<gm::StateVector<double>> xs(256);
  for (auto& x : xs) x << u(15e3, 120e3), u(-1, 1), u(-1, 1), u(600, 5500), u(-0.4, 0.05), u(-3, 3);
  return xs;
}

void BM_TimeRatesNominal(benchmark::State& st) {
  const auto m = gm::make_entry_model(gm::Planet::simulation(), gm::Vehicle{},
                                      gm::make_atmosphere(gm::AtmosphereVariant::Nominal),
                                      gm::AeroTable::representative());
  const auto xs = states();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(gm::time_rates(m, xs[i++ & 255], 0.5));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_TimeRatesNominal);

void BM_TimeRatesPerturbedWithWind(benchmark::State& st) {
  gm::AtmospherePerturbation ap;
  ap.blend = 0.3;
  ap.amplitude_entry = 0.1;
  gm::AeroPerturbation cp;
  cp.cd_amplitude = 0.02;
  const auto m = gm::make_entry_model(
      gm::Planet::simulation(), gm::Vehicle{},
      gm::PerturbedAtmosphere(gm::make_atmosphere(gm::AtmosphereVariant::ColdClear),
                              gm::make_atmosphere(gm::AtmosphereVariant::Nominal),
                              gm::make_atmosphere(gm::AtmosphereVariant::WarmDusty), ap),
      gm::PerturbedAero(gm::AeroTable::representative(), cp));
  const auto xs = states();
  const gm::Vector3<double> wind(10.0, -20.0, 1.0);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(gm::time_rates(m, xs[i++ & 255], 0.5, wind));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_TimeRatesPerturbedWithWind);

void BM_TimeRatesAutoDiffJacobian(benchmark::State& st) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const auto m = gm::make_entry_model(gm::Planet::simulation(), gm::Vehicle{},
                                      gm::make_atmosphere(gm::AtmosphereVariant::Nominal),
                                      gm::AeroTable::representative());
  const auto xs = states();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& x = xs[i++ & 255];
    gm::StateVector<AD> xa;
    for (int k = 0; k < 6; ++k) xa[k] = AD(x[k], 7, k);
    benchmark::DoNotOptimize(gm::time_rates(m, xa, AD(0.5, 7, 6)));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_TimeRatesAutoDiffJacobian);

void BM_EnergyRates(benchmark::State& st) {
  const auto m = gm::make_entry_model(gm::Planet::guidance(), gm::Vehicle{},
                                      gm::make_atmosphere(gm::AtmosphereVariant::Nominal),
                                      gm::AeroTable::representative());
  const auto xs = states();
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(gm::energy_rates(m, xs[i++ & 255], 0.5));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_EnergyRates);

}  // namespace
