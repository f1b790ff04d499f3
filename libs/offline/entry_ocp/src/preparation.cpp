#include "gnc/entry_ocp/preparation.hpp"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "gnc/entry_ocp/bound_activation.hpp"
#include "gnc/feedback_law/norm_weights.hpp"
#include "gnc/ocp/kkt_point.hpp"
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

// --- worker results through a file: the primal-dual solution of each sub-problem ---
void write_vec(std::FILE* f, const Eigen::VectorXd& v) {
  const int n = static_cast<int>(v.size());
  std::fwrite(&n, sizeof n, 1, f);
  std::fwrite(v.data(), sizeof(double), n, f);
}
bool read_vec(std::FILE* f, Eigen::VectorXd& v) {
  int n = 0;
  if (std::fread(&n, sizeof n, 1, f) != 1 || n < 0) return false;
  v.resize(n);
  return std::fread(v.data(), sizeof(double), n, f) == static_cast<size_t>(n);
}
void write_result(std::FILE* f, int k, const ocp::NlpSolution& s, double wall) {
  const int head[4] = {k, s.status, s.success ? 1 : 0, s.iterations};
  std::fwrite(head, sizeof head, 1, f);
  std::fwrite(&s.f, sizeof s.f, 1, f);
  std::fwrite(&wall, sizeof wall, 1, f);
  write_vec(f, s.z);
  write_vec(f, s.lambda);
  write_vec(f, s.z_L);
  write_vec(f, s.z_U);
}
bool read_result(std::FILE* f, int& k, ocp::NlpSolution& s, double& wall) {
  int head[4];
  if (std::fread(head, sizeof head, 1, f) != 1) return false;
  k = head[0];
  s.status = head[1];
  s.success = head[2] != 0;
  s.iterations = head[3];
  s.status_name = ocp::ipopt_status_name(s.status);
  return std::fread(&s.f, sizeof s.f, 1, f) == 1 && std::fread(&wall, sizeof wall, 1, f) == 1 && read_vec(f, s.z) &&
         read_vec(f, s.lambda) && read_vec(f, s.z_L) && read_vec(f, s.z_U);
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
  Preparation prep{solve_refined(pb, p0, o.grid, o.refine_passes, o.solver), {}, {}, 0, 0, 0};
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

  // Solves in worker processes; a shared counter drives the progress display.
  const auto t1 = Clock::now();
  const int jobs = std::max(1, std::min(o.jobs, n));
  auto* done = static_cast<std::atomic<int>*>(
      mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  if (done == MAP_FAILED) throw std::runtime_error("prepare: mmap failed");
  new (done) std::atomic<int>(0);
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  std::vector<std::filesystem::path> files;
  std::vector<pid_t> pids;
  for (int r = 0; r < jobs; ++r) {
    files.push_back(tmp / ("gnc_prepare_" + std::to_string(getpid()) + "_" + std::to_string(r) + ".bin"));
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("prepare: fork failed");
    if (pid == 0) {
      std::FILE* f = std::fopen(files[r].c_str(), "wb");
      if (!f) _exit(3);
      for (int k = r; k < n; k += jobs) {
        ocp::NlpSolution s;
        double wall = 0.0;
        solve_one(k, s, wall);
        write_result(f, k, s, wall);
        done->fetch_add(1);
      }
      _exit(std::fclose(f) == 0 ? 0 : 4);
    }
    pids.push_back(pid);
  }
  int last_shown = -1;
  for (;;) {
    const int d = done->load();
    if (progress && d != last_shown) {
      const double el = since(t1);
      *progress << "\rsub-problems " << d << "/" << n << "  elapsed " << static_cast<int>(el) << " s  ETA "
                << (d > 0 ? static_cast<int>(el / d * (n - d)) : -1) << " s   " << std::flush;
      last_shown = d;
    }
    if (d >= n) break;
    bool alive = false;
    for (pid_t p : pids) alive = alive || waitpid(p, nullptr, WNOHANG) == 0;
    if (!alive && done->load() < n) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (progress) *progress << "\n";
  std::string failure;
  for (size_t r = 0; r < pids.size(); ++r) {
    int st = 0;
    waitpid(pids[r], &st, 0);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) failure = "prepare: worker " + std::to_string(r) + " failed";
  }
  munmap(done, sizeof(std::atomic<int>));
  std::vector<int> got(n, 0);
  for (const auto& path : files) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f) {
      int k = 0;
      ocp::NlpSolution s;
      double wall = 0;
      while (read_result(f, k, s, wall))
        if (k >= 0 && k < n) prep.subproblems[k].solution = s, prep.subproblems[k].solve_s = wall, got[k] = 1;
      std::fclose(f);
    }
    std::filesystem::remove(path);
  }
  if (!failure.empty()) throw std::runtime_error(failure);
  for (int k = 0; k < n; ++k) {
    const SubProblem& sp = prep.subproblems[k];
    if (!got[k]) throw std::runtime_error("prepare: no result for sub-problem " + std::to_string(k));
    if (!sp.solution.success)
      throw std::runtime_error("prepare: sub-problem " + std::to_string(k) + " (tau " + std::to_string(sp.tau) +
                               "): Ipopt returned " + sp.solution.status_name);
  }

  // Sensitivity analysis (no Ipopt: threads are safe here), results by index.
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
  for (int k = 0; k < n; ++k)
    if (!errors[k].empty())
      throw std::runtime_error("prepare: sensitivity analysis of sub-problem " + std::to_string(k) + ": " + errors[k]);
  prep.subproblems_s = since(t1);

  // The catalog.
  feedback_law::Catalog& c = prep.catalog;
  c.problem = std::string("mars_entry/time/") + method_name(o.grid.method) + "/" + std::to_string(L.lu()) + "x" +
              std::to_string(L.arcs());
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
