#include "gnc/campaign/runner.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "gnc/campaign/target_dynamic_pressure.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/launch/in_process.hpp"
#include "gnc/launch/launch.hpp"
#include "gnc/models/constants.hpp"
#include "gnc/random/random_source.hpp"
#include "gnc/scenario/dump.hpp"

namespace gnc::campaign {

namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error(p.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

struct Flown {
  nodes::RunSummary summary;
  std::string trajectory_csv;
};

// One run through the distributed nodes (gnc launch) in a private temporary folder.
Flown run_dds(const scenario::Scenario& s, const std::string& bin_dir, uint64_t case_index,
                          const std::string& mode) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
      ("gnc_mc_" + std::to_string(::getpid()) + "_" + std::to_string(case_index) + "_" + mode + "_" +
       std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  struct Cleanup {
    std::filesystem::path d;
    ~Cleanup() { std::error_code ec; std::filesystem::remove_all(d, ec); }
  } cleanup{dir};
  { std::ofstream(dir / "case.yaml") << scenario::dump_scenario(s); }
  launch::LaunchOptions o;
  o.scenario_path = (dir / "case.yaml").string();
  o.out_dir = (dir / "out").string();
  o.bin_dir = bin_dir;
  std::ostringstream out, err;
  const int rc = launch::launch(o, out, err);
  const std::filesystem::path summary = dir / "out" / "summary.json";
  if (!std::filesystem::exists(summary))
    throw std::runtime_error("gnc launch exited " + std::to_string(rc) + ": " + err.str());
  return {nodes::parse_summary_json(read_text(summary)), read_text(dir / "out" / "trajectory.csv")};
}

Flown run_local(const scenario::Scenario& s) {
  launch::InProcessRun r = launch::run_in_process(s);
  return {r.summary, std::move(r.trajectory_csv)};
}

}  // namespace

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
  // Reverse of the bearing target -> entry (as in nodes::miss_distance).
  return guidance::bearing_to(s.target.longitude_deg * d, s.target.latitude_deg * d, s.entry.longitude_deg * d,
                              s.entry.latitude_deg * d) + models::kPi;
}

CampaignRuns run_campaign(const scenario::Scenario& base, const std::vector<GuidanceMode>& modes,
                          const CampaignOptions& o) {
  const size_t total = o.cases.size() * modes.size();
  std::vector<CaseRow> rows(total);
  std::vector<History> histories(total);  // empty where not kept
  std::atomic<size_t> next{0};
  std::mutex progress_mutex;
  size_t done = 0;
  auto work = [&] {
    for (size_t i = next++; i < total; i = next++) {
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
        const Flown r = o.transport == Transport::Dds ? run_dds(s, o.bin_dir, k, mode.name) : run_local(s);
        set_outcome(row, r.summary, s.target.velocity_mps);
        row.chute_q_target_pa = target_dynamic_pressure_pa(s);
        row.terminal_course_deg = guidance::wrap_angle(terminal_heading_deg(r.trajectory_csv) * models::kPi / 180.0 -
                                                       approach_course_rad(s)) * 180.0 / models::kPi;
        if (k < o.histories && row.completed) {
          histories[i] = decimate_trajectory(r.trajectory_csv, o.history_period_s);
          histories[i].index = k;
          histories[i].mode = mode.name;
        }
      } catch (const std::exception& e) {
        row.completed = false;
        row.message = std::string("exception: ") + e.what();
      }
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (o.progress) o.progress(done, total, row);
    }
  };
  // dds: each worker runs one launch at a time (four node processes on a domain of its own lease).
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<size_t>(total, 1))));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  CampaignRuns out;
  out.rows = std::move(rows);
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
