#include "gnc/entry_ocp/preparation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "gnc/entry/planet_model.hpp"
#include "gnc/entry_ocp/bound_activation.hpp"
#include "gnc/feedback_law/norm_weights.hpp"
#include "gnc/ocp/kkt_point.hpp"
#include "gnc/ocp/process_pool.hpp"
#include "gnc/sensitivity/transcription.hpp"

namespace gnc::entry_ocp {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Eigen::MatrixXd nominal_states(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& z,
                               const Eigen::VectorXd& p) {
  return sensitivity::Transcription<entry::TimeProblem>(pb, L).integrated_states(z, p);
}

Eigen::VectorXd subproblem_parameters(const Eigen::VectorXd& p0, const Eigen::MatrixXd& X, int i) {
  Eigen::VectorXd p = p0;
  p[entry::kDL] = p[entry::kDD] = p[entry::kDM] = 0.0;
  for (int j = 0; j < 6; ++j) p[entry::kHs + j] = X(i, j);  // (5.52)
  return p;
}

// --- worker results as bytes: the primal-dual solution of each sub-problem ---
void put_vec(std::string& out, const Eigen::VectorXd& v) {
  const int n = static_cast<int>(v.size());
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * static_cast<size_t>(n));
}
bool get_vec(const std::string& in, size_t& at, Eigen::VectorXd& v) {
  int n = 0;
  if (at + sizeof n > in.size()) return false;
  std::memcpy(&n, in.data() + at, sizeof n);
  at += sizeof n;
  if (n < 0 || at + sizeof(double) * static_cast<size_t>(n) > in.size()) return false;
  v.resize(n);
  std::memcpy(v.data(), in.data() + at, sizeof(double) * static_cast<size_t>(n));
  at += sizeof(double) * static_cast<size_t>(n);
  return true;
}
std::string encode_result(const ocp::NlpSolution& s, double wall) {
  const int head[3] = {s.status, s.success ? 1 : 0, s.iterations};
  std::string out(reinterpret_cast<const char*>(head), sizeof head);
  out.append(reinterpret_cast<const char*>(&s.f), sizeof s.f);
  out.append(reinterpret_cast<const char*>(&wall), sizeof wall);
  put_vec(out, s.z);
  put_vec(out, s.lambda);
  put_vec(out, s.z_L);
  put_vec(out, s.z_U);
  return out;
}
bool decode_result(const std::string& in, ocp::NlpSolution& s, double& wall) {
  int head[3];
  if (in.size() < sizeof head + 2 * sizeof(double)) return false;
  std::memcpy(head, in.data(), sizeof head);
  size_t at = sizeof head;
  std::memcpy(&s.f, in.data() + at, sizeof s.f);
  std::memcpy(&wall, in.data() + at + sizeof s.f, sizeof wall);
  at += sizeof s.f + sizeof wall;
  s.status = head[0];
  s.success = head[1] != 0;
  s.iterations = head[2];
  s.status_name = ocp::ipopt_status_name(s.status);
  return get_vec(in, at, s.z) && get_vec(in, at, s.lambda) && get_vec(in, at, s.z_L) && get_vec(in, at, s.z_U);
}

}  // namespace

std::vector<int> nominal_reference_indices(const std::vector<double>& tau, int references, double tnom_end) {
  int last = 0;
  while (last + 1 < static_cast<int>(tau.size()) - 1 && tau[last + 1] <= tnom_end) ++last;
  if (references < 1 || references > last + 1)
    throw std::invalid_argument("T_nom: " + std::to_string(references) + " references need at least as many grid points in [0, " +
                                std::to_string(tnom_end) + "] (there are " + std::to_string(last + 1) + ")");
  std::vector<int> idx(references);
  for (int k = 0; k < references; ++k)
    idx[k] = references == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(k) * last / (references - 1)));
  return idx;
}

Eigen::VectorXd restricted_start(const entry::TimeProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& z,
                                 const Eigen::VectorXd& p, double tau_i) {
  return interpolate_solution(pb, L, z, p, L, tau_i);
}

Preparation prepare(const entry::TimeProblem& pb, const Eigen::VectorXd& p0, const PrepareOptions& o,
                    std::ostream* progress) {
  const auto t0 = Clock::now();
  Preparation prep{solve_refined(pb, p0, o.grid, o.refine_passes, o.solver), {}, {}, {}, 0, 0, 0};
  prep.nominal_s = since(t0);
  const sensitivity::Layout& L = prep.nominal.solved.nlp.layout();
  const Eigen::VectorXd& zn = prep.nominal.solved.solution.z;
  const Eigen::MatrixXd X = nominal_states(pb, L, zn, p0);
  const std::vector<int> idx = nominal_reference_indices(L.tau, o.references, o.tnom_end);
  const int n = static_cast<int>(idx.size());
  if (progress)
    *progress << "nominal: " << prep.nominal.solved.solution.iterations << " Ipopt iterations on the final grid, "
              << prep.nominal_s << " s; " << n << " sub-problems on " << o.jobs << " job(s)\n"
              << std::flush;

  prep.subproblems.resize(n);
  for (int k = 0; k < n; ++k) {
    prep.subproblems[k].grid_index = idx[k];
    prep.subproblems[k].tau = L.tau[idx[k]];
    prep.subproblems[k].p0 = subproblem_parameters(p0, X, idx[k]);
  }
  auto solve_one = [&](int k, ocp::NlpSolution& s, double& wall) {
    const SubProblem& sp = prep.subproblems[k];
    const Solved r = solve_warm(pb, L, sp.p0, restricted_start(pb, L, zn, p0, sp.tau), nullptr, o.solver);
    s = r.solution;
    wall = r.wall_s;
  };

  // Solves in worker processes (ocp::run_in_workers: Ipopt is not thread-safe).
  const auto t1 = Clock::now();
  const std::vector<std::string> results = ocp::run_in_workers(
      n, o.jobs,
      [&](int k) {
        ocp::NlpSolution s;
        double wall = 0.0;
        solve_one(k, s, wall);
        return encode_result(s, wall);
      },
      [&](int d, int total) {
        if (!progress) return;
        const double el = since(t1);
        *progress << "\rsub-problems " << d << "/" << total << "  elapsed " << static_cast<int>(el) << " s  ETA "
                  << (d > 0 ? static_cast<int>(el / d * (total - d)) : -1) << " s   " << std::flush;
      });
  if (progress) *progress << "\n";
  std::vector<int> got(n, 0);
  for (int k = 0; k < n; ++k) got[k] = decode_result(results[k], prep.subproblems[k].solution, prep.subproblems[k].solve_s);
  for (int k = 0; k < n; ++k) {
    const SubProblem& sp = prep.subproblems[k];
    if (!got[k]) throw std::runtime_error("prepare: no result for sub-problem " + std::to_string(k));
    if (!sp.solution.success)
      throw std::runtime_error("prepare: sub-problem " + std::to_string(k) + " (tau " + std::to_string(sp.tau) +
                               "): Ipopt returned " + sp.solution.status_name);
  }

  // Sensitivity analysis (no Ipopt: threads are safe here), results by index.
  const int jobs = std::max(1, std::min(o.jobs, n));
  std::atomic<int> next{0};
  std::vector<std::string> errors(n);
  auto analyse_all = [&]() {
    for (int k = next++; k < n; k = next++) {
      SubProblem& sp = prep.subproblems[k];
      try {
        EntryNlp nlp = make_nlp(pb, L, sp.p0);
        const ocp::KktPoint kkt = ocp::kkt_point(nlp, sp.solution);
        sp.analysis = ocp::analyse(kkt);
        // v_f <= max_final_velocity may become active online (docs/feedback_law.md "Bound activation")
        const int vf = L.x(L.lx() - 1, entry::kXV);
        bool active = false;
        for (const sensitivity::ActiveBound& b : sp.analysis.data.active_bounds) active = active || b.variable == vf;
        if (!active) {
          try {
            sp.analysis.data.activations.push_back(bound_activation(kkt, vf, true));
          } catch (const ocp::SensitivityError&) {
            // augmented KKT matrix singular (late sub-problems): the bound ends the corrector there
          }
        }
        sp.limits = ocp::validity_limits(kkt, sp.analysis);
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int r = 0; r < jobs; ++r) pool.emplace_back(analyse_all);
  for (auto& t : pool) t.join();
  if (!errors[0].empty())
    throw std::runtime_error("prepare: sensitivity analysis of sub-problem 0: " + errors[0]);
  // A later sub-problem whose KKT system is degenerate is left out of T_nom: Theta then corrects
  // from its neighbours (preparation.hpp, step 4).
  std::vector<SubProblem> analysed;
  for (int k = 0; k < n; ++k) {
    if (errors[k].empty()) {
      analysed.push_back(std::move(prep.subproblems[k]));
      continue;
    }
    prep.left_out.push_back({prep.subproblems[k].tau, errors[k]});
    if (progress)
      *progress << "sub-problem " << k << " (tau " << prep.subproblems[k].tau << ") left out of the catalog: " << errors[k]
                << "\n";
  }
  prep.subproblems = std::move(analysed);
  prep.subproblems_s = since(t1);

  // The catalog.
  feedback_law::Catalog& c = prep.catalog;
  c.problem = std::string("mars_entry/time/") + method_name(o.grid.method) + "/" + std::to_string(L.lu()) + "x" +
              std::to_string(L.arcs()) + entry::problem_suffix(pb.model().planet);
  c.layout = L;
  c.np = entry::kNumParams;
  c.nominal_duration = zn[L.td()];
  std::vector<Eigen::VectorXd> diag;
  for (const SubProblem& sp : prep.subproblems) diag.push_back(sp.limits.weights);
  c.weights = feedback_law::mean_normalised_weights(diag);  // (5.61)
  for (int i = 0; i + 1 < L.lu(); ++i) c.dense_tau.push_back(L.tau[i]);
  c.dense_p.resize(entry::kNumParams, static_cast<int>(c.dense_tau.size()));
  for (int i = 0; i < static_cast<int>(c.dense_tau.size()); ++i) c.dense_p.col(i) = subproblem_parameters(p0, X, i);
  for (const SubProblem& sp : prep.subproblems) {
    feedback_law::Reference r;
    r.tau = sp.tau;
    r.time = sp.tau * c.nominal_duration;
    r.data = sp.analysis.data;
    if (!o.multipliers) {
      r.data.mu0.resize(0);
      r.data.dmudp.resize(0, 0);
      r.data.dmudq.resize(0, 0);
    }
    c.references.push_back(std::move(r));
  }
  c.nominal_tau = L.tau;
  c.nominal_u = Eigen::MatrixXd(1, L.lu());
  for (int i = 0; i < L.lu(); ++i) c.nominal_u(0, i) = zn[L.u(i, 0)];
  c.nominal_x = X.transpose();
  prep.wall_s = since(t0);
  return prep;
}

}  // namespace gnc::entry_ocp
