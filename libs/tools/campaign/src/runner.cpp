#include "gnc/campaign/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "gnc/campaign/target_dynamic_pressure.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/constants.hpp"
#include "gnc/random/random_source.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/scenario/dump.hpp"

namespace gnc::campaign {

uint64_t case_seed(uint64_t campaign_seed, uint64_t case_index) { return random::derive_seed(campaign_seed, case_index); }

scenario::Scenario case_scenario(const scenario::Scenario& base, const GuidanceMode& mode, uint64_t campaign_seed,
                                 uint64_t case_index) {
  const uint64_t seed = case_seed(campaign_seed, case_index);
  scenario::Scenario s = apply_dispersion(base, draw_dispersion(seed), seed);
  mode.configure(s);
  return s;
}

double approach_course_rad(const scenario::Scenario& s) {
  const double d = models::kPi / 180.0;
  // Reverse of the bearing target -> entry (as in guidance::miss_distance).
  return guidance::bearing_to(s.target.longitude_deg * d, s.target.latitude_deg * d, s.entry.longitude_deg * d,
                              s.entry.latitude_deg * d) + models::kPi;
}

CampaignRuns run_campaign(const scenario::Scenario& base, const std::vector<GuidanceMode>& modes,
                          const CampaignOptions& o) {
  // The output: every (case, mode) in order, kept or to fly.
  std::map<std::pair<uint64_t, std::string>, size_t> kept;
  for (size_t i = 0; i < o.kept.size(); ++i) kept[{o.kept[i].index, o.kept[i].mode}] = i;
  std::map<std::pair<uint64_t, std::string>, size_t> kept_history;
  for (size_t i = 0; i < o.kept_histories.size(); ++i)
    kept_history[{o.kept_histories[i].index, o.kept_histories[i].mode}] = i;
  const size_t slots = o.cases.size() * modes.size();
  std::vector<CaseRow> rows(slots);
  std::vector<History> histories(slots);  // empty where not kept
  std::vector<size_t> todo;               // slots to fly
  for (size_t i = 0; i < slots; ++i) {
    const auto key = std::make_pair(o.cases[i / modes.size()], modes[i % modes.size()].name);
    const auto k = kept.find(key);
    if (k == kept.end()) {
      todo.push_back(i);
      continue;
    }
    rows[i] = o.kept[k->second];
    if (const auto h = kept_history.find(key); h != kept_history.end()) histories[i] = o.kept_histories[h->second];
  }
  const size_t total = todo.size();
  CampaignRuns out;
  // The modes' preparations of the cases they fly, first, while the process has one thread (they
  // may fork workers). prepared[m][c]: case c's, where mode m prepared it.
  std::vector<std::vector<CasePreparation>> prepared(modes.size());
  const auto prep_start = std::chrono::steady_clock::now();
  for (size_t m = 0; m < modes.size(); ++m) {
    if (!modes[m].prepare) continue;
    std::vector<size_t> which;
    std::vector<scenario::Scenario> cases;
    for (size_t i : todo) {
      if (i % modes.size() != m) continue;
      const uint64_t seed = case_seed(o.seed, o.cases[i / modes.size()]);
      which.push_back(i / modes.size());
      cases.push_back(apply_dispersion(base, draw_dispersion(seed), seed));
    }
    if (cases.empty()) continue;
    const std::vector<CasePreparation> p = modes[m].prepare(cases, std::max(1, o.jobs), o.preparation_log);
    if (p.size() != cases.size())
      throw std::runtime_error("mode " + modes[m].name + ": its preparation gave a wrong number of cases");
    prepared[m].resize(o.cases.size());
    for (size_t c = 0; c < p.size(); ++c) {
      prepared[m][which[c]] = p[c];
      out.preparations.push_back({o.cases[which[c]], modes[m].name, p[c].wall_s});
    }
  }
  out.preparation_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - prep_start).count();
  std::atomic<size_t> next{0};
  std::mutex finished_mutex;
  size_t done = 0;
  long peak_rss_kb = 0;
  auto work = [&] {
    RunWorker worker(o.worker);
    for (size_t t = next++; t < total; t = next++) {
      const size_t i = todo[t];
      const uint64_t k = o.cases[i / modes.size()];
      const GuidanceMode& mode = modes[i % modes.size()];
      CaseRow& row = rows[i];
      row.index = k;
      row.mode = mode.name;
      row.seed = case_seed(o.seed, k);
      row.dispersion = draw_dispersion(row.seed);
      try {
        scenario::Scenario s = case_scenario(base, mode, o.seed, k);
        if (o.case_hook) o.case_hook(k, mode.name, s);
        const WorkerResult r = worker.fly(scenario::dump_scenario(s), o.run_timeout_s, [&](pid_t pid) {
          if (o.run_started) o.run_started(k, mode.name, pid);
        });
        if (!r.failure.empty()) {
          row.completed = false;
          row.message = r.failure;
        } else {
          set_outcome(row, nodes::parse_summary_json(r.summary_json), s.target.velocity_mps);
          if (!prepared[i % modes.size()].empty())
            row.message = prepared[i % modes.size()][i / modes.size()].note + "; " + row.message;
          row.chute_q_target_pa = target_dynamic_pressure_pa(s);
          row.chute_q_limit_pa = scenario::max_dynamic_pressure_pa(s);
          row.chute_mach = terminal_value(r.trajectory_csv, "mach");
          row.terminal_course_deg =
              guidance::wrap_angle(terminal_value(r.trajectory_csv, "heading_deg") * models::kPi / 180.0 -
                                   approach_course_rad(s)) * 180.0 / models::kPi;
          if (k < o.histories && row.completed) {
            histories[i] = decimate_trajectory(r.trajectory_csv, o.history_period_s);
            histories[i].index = k;
            histories[i].mode = mode.name;
          }
        }
      } catch (const std::exception& e) {
        row.completed = false;
        row.message = std::string("exception: ") + e.what();
        histories[i] = History{};
      }
      std::lock_guard<std::mutex> lock(finished_mutex);
      ++done;
      if (o.finished) o.finished(done, total, row, histories[i].size() ? &histories[i] : nullptr);
    }
    worker.finish();  // its peak memory is known once it has ended
    std::lock_guard<std::mutex> lock(finished_mutex);
    peak_rss_kb = std::max(peak_rss_kb, worker.peak_rss_kb());
  };
  // Each thread drives one worker process, which flies one run at a time.
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<size_t>(total, 1))));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  out.rows = std::move(rows);
  out.flown = total;
  out.worker_peak_rss_kb = peak_rss_kb;
  for (History& h : histories)
    if (h.size()) out.histories.push_back(std::move(h));
  return out;
}

std::vector<uint64_t> shard_cases(uint64_t cases, uint64_t shard, uint64_t shards) {
  if (shards == 0 || shard >= shards) throw std::invalid_argument("shard must be I/N with 0 <= I < N");
  std::vector<uint64_t> out;
  for (uint64_t k = shard; k < cases; k += shards) out.push_back(k);
  return out;
}

}  // namespace gnc::campaign
