#include "gnc/campaign/oracle_mode.hpp"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include "gnc/ocp/process_pool.hpp"
#include "gnc/oracle/oracle.hpp"
#include "gnc/scenario/derived.hpp"

namespace gnc::campaign {

namespace {

// One case's plan as it crosses from a worker process: the wall time, the note, and the command
// of every tick (the schedule's times are k step_s, recomputed exactly as oracle::command_schedule
// computes them); an empty schedule with the note "oracle failed: ..." for a case that threw.
struct Record {
  double wall_s = 0.0;
  std::string note;
  std::vector<double> banks_deg;
};

std::string encode(const Record& r) {
  std::string out;
  auto put = [&out](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  const uint64_t nb = r.banks_deg.size(), nn = r.note.size();
  put(&r.wall_s, sizeof r.wall_s);
  put(&nn, sizeof nn);
  put(r.note.data(), nn);
  put(&nb, sizeof nb);
  put(r.banks_deg.data(), nb * sizeof(double));
  return out;
}

Record decode(const std::string& bytes) {
  Record r;
  size_t at = 0;
  auto get = [&](void* p, size_t n) {
    if (at + n > bytes.size()) throw std::runtime_error("oracle: truncated plan record");
    std::memcpy(p, bytes.data() + at, n);
    at += n;
  };
  uint64_t nn = 0, nb = 0;
  get(&r.wall_s, sizeof r.wall_s);
  get(&nn, sizeof nn);
  r.note.resize(nn);
  get(r.note.data(), nn);
  get(&nb, sizeof nb);
  r.banks_deg.resize(nb);
  get(r.banks_deg.data(), nb * sizeof(double));
  return r;
}

struct OracleState {
  oracle::Solution nominal;
  std::shared_ptr<const std::vector<scenario::BankPoint>> fallback;
  std::mutex mutex;
  std::map<uint64_t, Record> plans;  // by case seed

  Record solve(const scenario::Scenario& s) const {
    const auto t0 = std::chrono::steady_clock::now();
    Record r;
    try {
      const oracle::Plan p = oracle::plan(oracle::make_world(s), nominal, {}, fallback.get());
      r.note = p.note();
      for (const scenario::BankPoint& b : p.schedule) r.banks_deg.push_back(b.bank_deg);
    } catch (const std::exception& e) {
      r.note = std::string("oracle failed: ") + e.what();
      r.banks_deg.clear();
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
};

}  // namespace

GuidanceMode make_oracle_mode(const scenario::Scenario& base,
                              std::shared_ptr<const std::vector<scenario::BankPoint>> fallback,
                              std::ostream* progress) {
  auto state = std::make_shared<OracleState>();
  const auto t0 = std::chrono::steady_clock::now();
  state->nominal = oracle::solve_nominal(oracle::make_world(base));
  if (!state->nominal.success)
    throw std::runtime_error("oracle: the nominal problem gave " + state->nominal.status + " after " +
                             std::to_string(state->nominal.iterations) + " Ipopt iterations");
  state->fallback = std::move(fallback);
  if (progress)
    *progress << "  oracle nominal: " << state->nominal.iterations << " Ipopt iterations, "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
  GuidanceMode m;
  m.name = "oracle";
  m.prepare = [state](const std::vector<scenario::Scenario>& cases, int jobs, std::ostream* out) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<std::string> bytes = ocp::run_in_workers(
        static_cast<int>(cases.size()), jobs, [&](int k) { return encode(state->solve(cases[k])); },
        [&](int done, int n) {
          if (!out) return;
          const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          *out << "\r  oracle  " << done << "/" << n << " cases  elapsed " << static_cast<int>(el) << " s  ETA "
               << (done > 0 ? static_cast<int>(el / done * (n - done)) : -1) << " s   " << std::flush;
        });
    if (out) *out << "\n";
    std::vector<CasePreparation> prep;
    std::lock_guard<std::mutex> lock(state->mutex);
    for (size_t k = 0; k < cases.size(); ++k) {
      Record r = decode(bytes[k]);
      prep.push_back({r.wall_s, r.note});
      state->plans[cases[k].seed] = std::move(r);
    }
    return prep;
  };
  m.configure = [state](scenario::Scenario& s) {
    Record r;
    {
      std::lock_guard<std::mutex> lock(state->mutex);
      const auto it = state->plans.find(s.seed);
      if (it != state->plans.end()) r = it->second;
    }
    if (r.note.empty()) r = state->solve(s);  // not prepared: plan here (single-threaded callers)
    if (r.banks_deg.empty()) throw std::runtime_error(r.note);
    scenario::TrajectoryUpdate& u = s.guidance.trajectory_update;
    u.mode = scenario::UpdateMode::OpenLoop;
    const double step = scenario::step_s(s);
    s.guidance.open_loop.schedule.clear();
    for (size_t k = 0; k < r.banks_deg.size(); ++k)
      s.guidance.open_loop.schedule.push_back({static_cast<double>(k) * step, r.banks_deg[k]});
  };
  return m;
}

}  // namespace gnc::campaign
