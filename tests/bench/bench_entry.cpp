// Cost of the entry problem's pieces on the Section 6.5.1 grid (81 points, 20 arcs x 4 steps):
// one dynamics evaluation, the NLP constraints g(z, p), the first-order derivatives (gradient
// and Jacobian) and the exact Hessian that Ipopt requests every iteration.
#include <benchmark/benchmark.h>

#include "gnc/entry/parameters.hpp"
#include "gnc/entry_ocp/initial_guess.hpp"
#include "gnc/models/atmosphere_model.hpp"

namespace {
namespace ge = gnc::entry;
namespace eo = gnc::entry_ocp;

struct Setup {
  ge::TimeProblem pb{gnc::models::make_entry_model(gnc::models::Planet::guidance(), gnc::models::Vehicle{},
                                                   gnc::models::make_atmosphere(gnc::models::AtmosphereVariant::Nominal),
                                                   gnc::models::AeroTable::representative()),
                     ge::ProblemConfig{}};
  Eigen::VectorXd p = ge::nominal_parameters(gnc::models::EntryState{}, ge::TerminalTarget{});
  eo::EntryNlp nlp = eo::make_nlp(pb, eo::make_layout(gnc::sensitivity::equidistant_grid(81), eo::Method::MultipleShooting, 20), p);
  Setup() { eo::set_constant_bank_start(nlp, eo::best_constant_bank(pb, p)); }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_EntryDynamics(benchmark::State& st) {
  const Setup& s = setup();
  double x[7] = {40e3, 0.1, 0.42, 4000.0, -0.1, 1.7, 0.9}, u = 0.01, f[7];
  for (auto _ : st) {
    s.pb.dynamics(x, &u, s.p.data(), f);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_EntryDynamics);

void BM_EntryConstraints(benchmark::State& st) {
  const Setup& s = setup();
  Eigen::VectorXd g;
  const Eigen::VectorXd z = s.nlp.start();
  for (auto _ : st) {
    s.nlp.transcription().evaluate(z, s.p, g);
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(BM_EntryConstraints)->Unit(benchmark::kMicrosecond);

void BM_EntryFirstOrder(benchmark::State& st) {
  const Setup& s = setup();
  gnc::ocp::FirstOrder fo;
  const Eigen::VectorXd z = s.nlp.start();
  for (auto _ : st) {
    s.nlp.derivatives().first_order(z, s.p, fo);
    benchmark::DoNotOptimize(fo.jac.data());
  }
}
BENCHMARK(BM_EntryFirstOrder)->Unit(benchmark::kMillisecond);

void BM_EntryHessian(benchmark::State& st) {
  const Setup& s = setup();
  const Eigen::VectorXd z = s.nlp.start();
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(s.nlp.layout().ng());
  for (auto _ : st) benchmark::DoNotOptimize(s.nlp.derivatives().hessian(z, s.p, 1.0, lambda).data());
}
BENCHMARK(BM_EntryHessian)->Unit(benchmark::kMillisecond);

}  // namespace
