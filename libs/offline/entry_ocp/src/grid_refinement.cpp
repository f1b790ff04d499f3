#include "gnc/entry_ocp/grid_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gnc/sensitivity/transcription.hpp"

namespace gnc::entry_ocp {

namespace {

using X = Eigen::Matrix<double, entry::kNumStates, 1>;

X rate(const entry::TimeProblem& pb, const X& x, double u, const Eigen::VectorXd& p, double td) {
  X f;
  pb.dynamics(x.data(), &u, p.data(), f.data());
  return td * f;
}

// Fehlberg's RK4(5) tableau; returns the 5th-order solution of one step of length h in tau.
X rkf5_step(const entry::TimeProblem& pb, const X& x, double u0, double u1, const Eigen::VectorXd& p, double td,
            double h) {
  auto u = [&](double c) { return u0 + c * (u1 - u0); };
  const X k1 = h * rate(pb, x, u(0.0), p, td);
  const X k2 = h * rate(pb, x + k1 / 4.0, u(0.25), p, td);
  const X k3 = h * rate(pb, x + 3.0 / 32.0 * k1 + 9.0 / 32.0 * k2, u(3.0 / 8.0), p, td);
  const X k4 = h * rate(pb, x + 1932.0 / 2197.0 * k1 - 7200.0 / 2197.0 * k2 + 7296.0 / 2197.0 * k3, u(12.0 / 13.0), p, td);
  const X k5 = h * rate(pb, x + 439.0 / 216.0 * k1 - 8.0 * k2 + 3680.0 / 513.0 * k3 - 845.0 / 4104.0 * k4, u(1.0), p, td);
  const X k6 = h * rate(pb, x - 8.0 / 27.0 * k1 + 2.0 * k2 - 3544.0 / 2565.0 * k3 + 1859.0 / 4104.0 * k4 - 11.0 / 40.0 * k5,
                        u(0.5), p, td);
  return x + 16.0 / 135.0 * k1 + 6656.0 / 12825.0 * k3 + 28561.0 / 56430.0 * k4 - 9.0 / 50.0 * k5 + 2.0 / 55.0 * k6;
}

X rk4_step(const entry::TimeProblem& pb, const X& x, double u0, double u1, const Eigen::VectorXd& p, double td,
           double h) {
  const double um = 0.5 * (u0 + u1);  // Remark 4.84, as the transcription
  const X k1 = rate(pb, x, u0, p, td), k2 = rate(pb, x + 0.5 * h * k1, um, p, td),
          k3 = rate(pb, x + 0.5 * h * k2, um, p, td), k4 = rate(pb, x + h * k3, u1, p, td);
  return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace

std::vector<double> local_errors(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& z,
                                 const Eigen::VectorXd& p) {
  const sensitivity::Transcription<entry::TimeProblem> tr(pb, L);
  const Eigen::MatrixXd Xs = tr.integrated_states(z, p);
  const double td = tr.duration(z, p);
  X scale;
  for (int j = 0; j < entry::kNumStates; ++j) {
    scale[j] = Xs.col(j).cwiseAbs().maxCoeff();
    if (j != entry::kXH && j != entry::kXV) scale[j] = std::max(scale[j], 1.0);
  }
  std::vector<double> e(L.lu() - 1);
  for (int i = 0; i + 1 < L.lu(); ++i) {
    const X x = Xs.row(i).transpose();
    const double u0 = z[L.u(i, 0)], u1 = z[L.u(i + 1, 0)], h = L.tau[i + 1] - L.tau[i];
    e[i] = ((rk4_step(pb, x, u0, u1, p, td, h) - rkf5_step(pb, x, u0, u1, p, td, h)).cwiseQuotient(scale))
               .cwiseAbs()
               .maxCoeff();
  }
  return e;
}

std::vector<double> equidistribute(const std::vector<double>& tau, const std::vector<double>& e) {
  const int n = static_cast<int>(tau.size());
  if (n < 2 || static_cast<int>(e.size()) != n - 1) throw std::invalid_argument("equidistribute: sizes differ");
  const double emax = *std::max_element(e.begin(), e.end());
  std::vector<double> cum(n, 0.0);
  for (int i = 0; i + 1 < n; ++i) {
    const double h = tau[i + 1] - tau[i];
    // floor keeps the density positive where the estimate is at round-off
    const double d = std::pow(std::max(e[i], 1e-6 * emax), 0.2) / h;
    cum[i + 1] = cum[i] + d * h;
  }
  std::vector<double> out(n);
  out[0] = 0.0;
  out[n - 1] = 1.0;
  int j = 0;
  for (int k = 1; k + 1 < n; ++k) {
    const double target = cum[n - 1] * k / (n - 1);
    while (cum[j + 1] < target) ++j;
    out[k] = tau[j] + (target - cum[j]) / (cum[j + 1] - cum[j]) * (tau[j + 1] - tau[j]);
  }
  return out;
}

Eigen::VectorXd interpolate_solution(const entry::TimeProblem& pb, const sensitivity::Layout& from,
                                     const Eigen::VectorXd& z, const Eigen::VectorXd& p,
                                     const sensitivity::Layout& to, double tau_start) {
  const sensitivity::Transcription<entry::TimeProblem> tr(pb, from);
  const Eigen::MatrixXd Xs = tr.integrated_states(z, p);
  auto at = [&](double t, auto&& value) {
    int i = static_cast<int>(std::upper_bound(from.tau.begin(), from.tau.end(), t) - from.tau.begin()) - 1;
    i = std::clamp(i, 0, from.lu() - 2);
    const double w = (t - from.tau[i]) / (from.tau[i + 1] - from.tau[i]);
    return (1.0 - w) * value(i) + w * value(i + 1);
  };
  auto map = [&](double t) { return tau_start + (1.0 - tau_start) * t; };  // (5.68)
  Eigen::VectorXd out = Eigen::VectorXd::Zero(to.nz());
  for (int i = 0; i < to.lu(); ++i) out[to.u(i, 0)] = at(map(to.tau[i]), [&](int k) { return z[from.u(k, 0)]; });  // (5.69a)
  for (int k = 0; k < to.lx(); ++k)
    for (int j = 0; j < to.nx; ++j)
      out[to.x(k, j)] = at(map(to.tau[to.nodes[k]]), [&](int m) { return Xs(m, j); });  // (5.69b)
  out[to.td()] = z[from.td()] * (1.0 - tau_start);  // (5.70)
  return out;
}

RefinedNominal solve_refined(const entry::TimeProblem& pb, const Eigen::VectorXd& p, const GridOptions& g, int passes,
                             const ocp::SolverOptions& options) {
  sensitivity::Layout L = make_layout(sensitivity::equidistant_grid(g.points), g.method, g.arcs);
  RefinedNominal r{solve_cold(pb, L, p, options), {}, {}, 0};
  for (int pass = 0;; ++pass) {
    const std::vector<double> e = local_errors(pb, r.solved.nlp.layout(), r.solved.solution.z, p);
    const auto [mn, mx] = std::minmax_element(e.begin(), e.end());
    r.max_error.push_back(*mx);
    r.error_ratio.push_back(*mx / std::max(*mn, 1e-300));
    if (pass == passes) break;
    const sensitivity::Layout next = make_layout(equidistribute(r.solved.nlp.layout().tau, e), g.method, g.arcs);
    const Eigen::VectorXd start = interpolate_solution(pb, r.solved.nlp.layout(), r.solved.solution.z, p, next);
    Solved s = solve_warm(pb, next, p, start, nullptr, options);
    if (!s.solution.success)
      throw std::runtime_error("grid refinement pass " + std::to_string(pass + 1) + ": Ipopt returned " +
                               s.solution.status_name);
    r.solved = std::move(s);
    r.passes = pass + 1;
  }
  return r;
}

}  // namespace gnc::entry_ocp
