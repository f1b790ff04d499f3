#include "gnc/entry_ocp/energy_nlp.hpp"

#include "gnc/models/energy.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::entry_ocp {

EnergyNlp make_energy_nlp(const entry::EnergyProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& p) {
  EnergyNlp nlp(pb, L, p);
  nlp.set_control_bounds(0, -kMaxBankRate, kMaxBankRate);
  nlp.set_state_bounds(entry::kXSigma, -kBankStateBound, kBankStateBound);
  nlp.set_bound(L.x(L.lx() - 1, entry::kXV), -EnergyNlp::kInf, pb.config().max_final_velocity);  // (6.22d)
  nlp.set_duration_bounds(kMinEnergyDrop, kMaxEnergyDrop);
  return nlp;
}

EnergySolved solve_energy_from_time(const entry::EnergyProblem& pb, const Solved& ts, const Eigen::VectorXd& p,
                                    const ocp::SolverOptions& options) {
  const sensitivity::Layout& Lt = ts.nlp.layout();
  const Eigen::MatrixXd X = ts.nlp.transcription().integrated_states(ts.solution.z, p);
  const int n = Lt.lu();
  std::vector<double> e(n);
  for (int i = 0; i < n; ++i) e[i] = models::specific_energy(pb.model().planet, X(i, entry::kXH), X(i, entry::kXV));
  const double ed = e[n - 1] - e[0];
  sensitivity::Layout Le = Lt;
  for (int i = 0; i < n; ++i) Le.tau[i] = (e[i] - e[0]) / ed;
  Le.tau[0] = 0.0;
  Le.tau[n - 1] = 1.0;
  for (int i = 1; i < n; ++i)
    if (!(Le.tau[i] > Le.tau[i - 1])) Le.tau[i] = Le.tau[i - 1] + 1e-9;  // energy not decreasing (never on a flight)
  Eigen::VectorXd z = ts.solution.z;  // same ordering: controls and node states carry over point by point
  for (int k = 0; k < Le.lx(); ++k)
    for (int j = 0; j < Le.nx; ++j) z[Le.x(k, j)] = X(Le.nodes[k], j);
  z[Le.td()] = ed;
  EnergySolved s{make_energy_nlp(pb, Le, p), {}};
  s.nlp.set_start(z);
  s.nlp.enable_scaling(1.0);
  s.solution = ocp::solve(s.nlp, options);
  return s;
}

}  // namespace gnc::entry_ocp
