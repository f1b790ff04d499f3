#include "gnc/campaign/campaign_cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "gnc/campaign/campaign_folder.hpp"
#include "gnc/campaign/campaign_plots.hpp"
#include "gnc/campaign/campaign_summary.hpp"
#include "gnc/campaign/row_journal.hpp"
#include "gnc/catalog_cache/catalog_cache.hpp"
#include "gnc/launch/output_dir.hpp"
#include "gnc/scenario/dump.hpp"
#include "gnc/scenario/scenario_error.hpp"

namespace gnc::campaign {

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::invalid_argument(p.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& p, const std::string& text) { replace_file(p.string(), text); }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

uint64_t parse_uint(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || *end || s[0] == '-') throw std::invalid_argument(what + ": expected a non-negative integer, got '" + s + "'");
  return v;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f s", s);
  return buf;
}

// Progress on stderr with the elapsed time and the ETA (elapsed x remaining / done): on a
// terminal a line rewritten in place after every run; otherwise (a log file) one line per 5 % of
// the runs. Then the final line with the wall time and cases per second.
class Progress {
 public:
  explicit Progress(std::ostream& err) : err_(err), tty_(::isatty(STDERR_FILENO) != 0), t0_(clock::now()) {}
  void update(size_t done, size_t total) {
    if (!tty_ && done * 20 / std::max<size_t>(total, 1) == last_twentieth_) return;
    last_twentieth_ = done * 20 / std::max<size_t>(total, 1);
    const double el = elapsed();
    const double eta = done ? el * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    err_ << (tty_ ? "\r" : "") << "  mc  " << done << "/" << total << " runs  " << (total ? 100 * done / total : 100)
         << " %  elapsed " << seconds(el) << "  ETA " << seconds(eta) << (tty_ ? "   " : "\n") << std::flush;
  }
  // A failed run, reported at once with its seed (on a terminal, on a line of its own).
  void failed(const CaseRow& r) {
    err_ << (tty_ ? "\r" : "") << "  case " << r.index << " (" << r.mode << ", seed " << r.seed
         << ") failed: " << r.message << "\n";
  }
  void finish(size_t runs, size_t cases, size_t failed, int workers, long peak_rss_kb) {
    const double el = elapsed();
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "  mc  %zu runs of %zu cases in %.1f s (%.2f cases/s), %zu failed; %d workers, peak %.0f MB each\n",
                  runs, cases, el, el > 0 ? static_cast<double>(cases) / el : 0.0, failed, workers,
                  static_cast<double>(peak_rss_kb) / 1024.0);
    err_ << (tty_ ? "\r" : "") << buf;
  }
  double elapsed() const { return std::chrono::duration<double>(clock::now() - t0_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  std::ostream& err_;
  bool tty_;
  clock::time_point t0_;
  size_t last_twentieth_ = 0;
};

void print_table(std::ostream& out, const std::string& summary_json, const std::vector<std::string>& modes) {
  const nlohmann::json j = nlohmann::json::parse(summary_json);
  char buf[400];
  std::snprintf(buf, sizeof buf, "  %-16s %-14s %9s %9s %9s %9s %9s %9s %9s\n", "mode", "quantity", "mean", "std", "p50",
                "p95", "p99", "p99.7", "max");
  out << buf;
  for (const std::string& m : modes) {
    const auto& mj = j.at("modes").at(m);
    for (const char* q : {"horizontal_km", "downrange_km", "crossrange_km", "altitude_km", "velocity_mps"}) {
      const auto& s = mj.at(q);
      std::snprintf(buf, sizeof buf, "  %-16s %-14s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", m.c_str(), q,
                    s.at("mean").get<double>(), s.at("std").get<double>(), s.at("p50").get<double>(),
                    s.at("p95").get<double>(), s.at("p99").get<double>(), s.at("p997").get<double>(),
                    s.at("max").get<double>());
      out << buf;
    }
    const auto& mach = mj.at("chute_mach");
    std::snprintf(buf, sizeof buf, "%.0f Pa", mj.at("chute_q_limit_pa").get<double>());
    out << "  " << m << ": " << mj.at("completed") << " completed, " << mj.at("failed") << " failed, "
        << mj.at("constraint_violations") << " constraint violations, " << mj.at("chute_q_over_limit")
        << " chute q over the limit " << buf << " (" << mj.at("chute_q_target_over_limit")
        << " at the target state itself), " << mj.at("chute_q_over_550") << " over 550 Pa\n";
    std::snprintf(buf, sizeof buf, "  %s: Mach at opening p50 %.2f, p95 %.2f, max %.2f\n", m.c_str(),
                  mach.at("p50").get<double>(), mach.at("p95").get<double>(), mach.at("max").get<double>());
    out << buf;
    if (j.contains("ratios_to_oracle") && j.at("ratios_to_oracle").contains(m)) {
      const auto& o = j.at("ratios_to_oracle").at(m);
      std::snprintf(buf, sizeof buf,
                    "  %s / oracle (paired by case): miss ratio p50 %.2f, p95 %.2f; excess p50 %.3f km, p95 %.3f km; "
                    "p95 ratio %.2f\n",
                    m.c_str(), o.at("miss_ratio").at("p50").get<double>(), o.at("miss_ratio").at("p95").get<double>(),
                    o.at("excess_km").at("p50").get<double>(), o.at("excess_km").at("p95").get<double>(),
                    o.at("statistic_ratio").at("p95").get<double>());
      out << buf;
    }
    if (j.contains("preparation") && j.at("preparation").contains(m)) {
      const auto& pj = j.at("preparation").at(m);
      const auto& pc = pj.at("per_case_s");
      std::snprintf(buf, sizeof buf,
                    "  %s: preparation of %d cases %.1f s of one process in all, per case mean %.2f s, p95 %.2f s, "
                    "max %.2f s\n",
                    m.c_str(), pj.at("cases").get<int>(), pj.at("sum_s").get<double>(), pc.at("mean").get<double>(),
                    pc.at("p95").get<double>(), pc.at("max").get<double>());
      out << buf;
    }
  }
}

// The figures into dir, listed on out; a plotting failure (e.g. no gnuplot) is a warning on err.
void plots(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes,
           const std::vector<History>& histories, std::ostream& out, std::ostream& err) {
  try {
    const std::vector<fs::path> pngs = write_campaign_plots(dir, rows, modes, histories);
    out << "  plots     ";
    for (size_t i = 0; i < pngs.size(); ++i) out << (i ? ", " : " ") << pngs[i].string();
    out << "\n";
  } catch (const std::exception& e) {
    err << "  warning: no plots: " << e.what() << "\n";
  }
}

// The histories.csv of dir, or none when the file does not exist.
std::vector<History> read_histories(const fs::path& dir) {
  const fs::path p = dir / "histories.csv";
  if (!fs::exists(p)) return {};
  return parse_histories_csv(read_text(p), p.string());
}

// The output folder: new, empty or written by gnc before (launch::claim_output_dir).
void claim(const std::string& dir, const char* option) {
  try {
    launch::claim_output_dir(dir);
  } catch (const launch::OutputRefused& e) {
    throw std::invalid_argument(std::string(option) + " " + dir + ": " + e.what());
  }
}

// Modes in order of first appearance.
std::vector<std::string> modes_of(const std::vector<CaseRow>& rows) {
  std::vector<std::string> modes;
  for (const CaseRow& r : rows)
    if (std::find(modes.begin(), modes.end(), r.mode) == modes.end()) modes.push_back(r.mode);
  return modes;
}

}  // namespace

void write_campaign(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes,
                    double wall_s, const std::vector<History>& histories,
                    const std::vector<PreparationTime>& preparations, double preparation_wall_s) {
  fs::create_directories(dir);
  std::string csv = csv_header();
  for (const CaseRow& r : rows) csv += csv_row(r);
  write_text(fs::path(dir) / "cases.csv", csv);
  write_text(fs::path(dir) / "summary.json",
             campaign_summary_json(rows, modes, wall_s, preparations, preparation_wall_s));
  if (!histories.empty()) write_text(fs::path(dir) / "histories.csv", histories_csv(histories));
  if (!preparations.empty()) write_text(fs::path(dir) / "preparation.csv", preparation_csv(preparations));
}

// The gnc program the workers run: beside this program, or in bin_dir.
std::string worker_program(const std::string& bin_dir) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = !bin_dir.empty() ? fs::path(bin_dir) : ec ? fs::path(".") : self.parent_path();
  const fs::path gnc = dir / "gnc";
  if (::access(gnc.c_str(), X_OK) != 0) throw std::invalid_argument(gnc.string() + ": the gnc program (the runs' worker) is missing");
  return gnc.string();
}

int run_mc(const McOptions& o, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  scenario::Scenario base;
  std::vector<GuidanceMode> modes;
  std::vector<std::string> names;
  CampaignOptions c;
  CampaignManifest manifest;
  Resume resume;
  std::optional<FolderLock> lock;  // held until the campaign is written
  try {
    base = catalog_cache::load_resolved_scenario(o.scenario_path, &err);
    if (o.cases == 0) throw std::invalid_argument("--cases: must be at least 1");
    c.seed = o.seed ? *o.seed : base.seed;
    if (o.transport != "in-process" && o.transport != "dds")
      throw std::invalid_argument("--transport: expected in-process or dds, got '" + o.transport + "'");
    c.worker.dds = o.transport == "dds";
    c.worker.bin_dir = o.bin_dir;
    c.worker.executable = worker_program(o.bin_dir);
    CampaignPlan& plan = manifest.plan;
    plan.cases = o.cases;
    if (o.only_case) {
      if (!o.shard.empty()) throw std::invalid_argument("--case and --shard exclude each other");
      plan.only_case = *o.only_case;
    } else if (!o.shard.empty()) {
      const std::vector<std::string> in = split(o.shard, '/');
      if (in.size() != 2 || o.shard.find('/') == std::string::npos)
        throw std::invalid_argument("--shard: expected I/N, got '" + o.shard + "'");
      plan.shard = parse_uint(in[0], "--shard I");
      plan.shards = parse_uint(in[1], "--shard N");
    }
    c.cases = plan.case_list();
    modes = make_modes(split(o.modes, ','), base, &err);
    for (const GuidanceMode& m : modes) names.push_back(m.name);
    manifest.identity = make_identity(scenario::dump_scenario(base), c.seed, names);
    claim(o.out_dir, "--out");
    lock.emplace(o.out_dir);
    resume = resume_folder(o.out_dir, manifest, o.histories);
  } catch (const scenario::ScenarioError& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "the guidance modes could not be prepared (catalog or open-loop profile): " << e.what() << "\n";
    return 2;
  }
  c.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  c.run_timeout_s = o.run_timeout_s;
  c.case_hook = o.case_hook;
  c.run_started = o.run_started;
  c.histories = o.histories;
  c.kept = std::move(resume.kept);
  c.kept_histories = std::move(resume.kept_histories);
  std::optional<RowJournal> journal;
  try {
    fs::create_directories(o.out_dir);
    write_text(fs::path(o.out_dir) / kManifestFile, manifest_json(manifest));
    journal.emplace(o.out_dir, c.kept, c.kept_histories);
    if (o.write_scenarios) fs::create_directories(fs::path(o.out_dir) / "scenarios");
  } catch (const std::exception& e) {
    err << o.out_dir << ": " << e.what() << "\n";
    return 2;
  }
  if (o.write_scenarios) {
    const fs::path scenarios = fs::path(o.out_dir) / "scenarios";
    c.case_hook = [hook = o.case_hook, scenarios](uint64_t k, const std::string& mode, scenario::Scenario& s) {
      if (hook) hook(k, mode, s);
      write_text(scenarios / ("case_" + std::to_string(k) + "_" + mode + ".yaml"), scenario::dump_scenario(s));
    };
  }
  const size_t to_fly = c.cases.size() * modes.size() - c.kept.size();
  const int workers = static_cast<int>(std::min<size_t>(static_cast<size_t>(c.jobs), std::max<size_t>(to_fly, 1)));
  if (!c.kept.empty() || resume.failed || resume.no_history || resume.torn_lines)
    err << "  mc  resuming " << o.out_dir << ": " << c.kept.size() << " runs done; flying " << resume.failed
        << " failed, " << resume.no_history << " without their history and "
        << to_fly - resume.failed - resume.no_history << " missing\n";
  char ready[120];
  std::snprintf(ready, sizeof ready, "  mc  %zu runs to fly on %d workers, ready after %.2f s\n", to_fly, workers,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  err << ready;
  c.preparation_log = &err;
  Progress progress(err);
  std::string journal_error;
  c.finished = [&](size_t done, size_t total, const CaseRow& r, const History* h) {
    try {
      if (journal_error.empty()) journal->append(r, h);
    } catch (const std::exception& e) {
      journal_error = e.what();
      err << "  " << journal_error << "\n";
    }
    if (!r.completed) progress.failed(r);
    progress.update(done, total);
  };
  const CampaignRuns runs = run_campaign(base, modes, c);
  journal.reset();
  const std::vector<CaseRow>& rows = runs.rows;
  const double wall_s = progress.elapsed();
  size_t failed = 0;
  for (const CaseRow& r : rows) failed += !r.completed;
  progress.finish(runs.flown, (runs.flown + modes.size() - 1) / modes.size(), failed, workers, runs.worker_peak_rss_kb);
  try {
    write_campaign(o.out_dir, rows, names, wall_s, runs.histories, runs.preparations, runs.preparation_wall_s);
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 2;
  }
  if (!journal_error.empty()) return 2;
  print_table(out, read_text(fs::path(o.out_dir) / "summary.json"), names);
  out << "  wall       campaign " << seconds(wall_s);
  if (!runs.preparations.empty()) out << ", of which the preparations (oracle solves) " << seconds(runs.preparation_wall_s);
  out << "\n  outputs    " << (fs::path(o.out_dir) / "cases.csv").string() << ", "
      << (fs::path(o.out_dir) / "summary.json").string() << "\n";
  if (o.plots) plots(o.out_dir, rows, names, runs.histories, out, err);
  return failed ? 1 : 0;
}

int merge_mc(const std::vector<std::string>& dirs, const std::string& out_dir, std::ostream& out, std::ostream& err,
             bool with_plots, bool allow_missing) {
  std::vector<CaseRow> rows;
  std::vector<History> histories;
  std::optional<CampaignManifest> campaign;
  std::string campaign_dir;
  std::vector<std::string> absent;  // folders without a campaign (e.g. a shard that never started)
  std::vector<RunKey> missing;
  double wall_s = 0.0;
  std::vector<PreparationTime> preparations;
  double preparation_wall_s = 0.0;
  try {
    if (dirs.empty()) throw std::invalid_argument("merge: no input folders");
    std::optional<uint64_t> cases;  // of the folders' plans (--case folders have none)
    for (const std::string& d : dirs) {
      if (!fs::exists(fs::path(d) / kManifestFile) && !fs::exists(fs::path(d) / "cases.csv")) {
        absent.push_back(d);
        continue;
      }
      CampaignFolder f = read_campaign_folder(d);
      if (!f.manifest) throw std::invalid_argument(d + ": holds a cases.csv but no " + std::string(kManifestFile) +
                                                   " (not a campaign folder of this version)");
      if (!campaign) {
        campaign = f.manifest;
        campaign_dir = d;
      }
      const std::string diff = first_difference(campaign->identity, f.manifest->identity);
      if (!diff.empty())
        throw std::invalid_argument("merge: " + d + " holds another campaign than " + campaign_dir + " (" + diff + ")");
      const CampaignPlan& p = f.manifest->plan;
      if (!p.only_case) {
        if (cases && *cases != p.cases)
          throw std::invalid_argument("merge: " + d + " is a part of --cases " + std::to_string(p.cases) + ", " +
                                      campaign_dir + " of --cases " + std::to_string(*cases));
        cases = p.cases;
      }
      if (f.torn_lines) err << "  " << d << ": a last line cut short (a killed campaign) is not merged\n";
      for (CaseRow& r : f.rows) rows.push_back(std::move(r));
      for (History& h : f.histories) histories.push_back(std::move(h));
      if (const fs::path p = fs::path(d) / "preparation.csv"; fs::exists(p))
        for (const PreparationTime& t : parse_preparation_csv(read_text(p), p.string())) preparations.push_back(t);
      const fs::path summary = fs::path(d) / "summary.json";
      if (!fs::exists(summary)) continue;  // a shard that did not finish
      try {
        const nlohmann::json sj = nlohmann::json::parse(read_text(summary));
        wall_s += sj.at("wall_s").get<double>();
        if (sj.contains("preparation")) preparation_wall_s += sj.at("preparation").at("wall_s").get<double>();
      } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(summary.string() + ": " + e.what());
      }
    }
    if (!campaign) throw std::invalid_argument("merge: none of the folders holds a campaign (" + dirs.front() + ", ...)");
    // Mode order: that of --modes.
    const std::vector<std::string>& modes = campaign->identity.modes;
    std::map<std::string, size_t> rank;
    for (size_t i = 0; i < modes.size(); ++i) rank[modes[i]] = i;
    std::stable_sort(rows.begin(), rows.end(), [&rank](const CaseRow& a, const CaseRow& b) {
      return a.index != b.index ? a.index < b.index : rank[a.mode] < rank[b.mode];
    });
    for (size_t i = 1; i < rows.size(); ++i)
      if (rows[i].index == rows[i - 1].index && rows[i].mode == rows[i - 1].mode)
        throw std::invalid_argument("merge: case " + std::to_string(rows[i].index) + " (" + rows[i].mode +
                                    ") appears twice");
    std::stable_sort(histories.begin(), histories.end(), [&rank](const History& a, const History& b) {
      return a.index != b.index ? a.index < b.index : rank[a.mode] < rank[b.mode];
    });
    std::stable_sort(preparations.begin(), preparations.end(), [&rank](const PreparationTime& a, const PreparationTime& b) {
      return rank[a.mode] != rank[b.mode] ? rank[a.mode] < rank[b.mode] : a.index < b.index;
    });
    // The whole campaign: its cases 0 .. N-1 (of --case folders only: just their rows).
    CampaignManifest merged{campaign->identity, CampaignPlan{}};
    if (cases) {
      merged.plan.cases = *cases;
      missing = missing_runs(merged.plan, modes, rows);
    }
    if ((!absent.empty() || !missing.empty()) && !allow_missing) {
      std::string why = "merge: the set is incomplete:";
      for (const std::string& d : absent) why += " " + d + " holds no campaign;";
      if (!missing.empty()) why += " " + std::to_string(missing.size()) + " runs missing (" + runs_text(missing) + ");";
      throw std::invalid_argument(why + " --allow-missing merges what there is");
    }
    if (fs::exists(fs::path(out_dir) / kManifestFile)) {
      const CampaignManifest there =
          parse_manifest(read_text(fs::path(out_dir) / kManifestFile), (fs::path(out_dir) / kManifestFile).string());
      const std::string diff = first_difference(there.identity, merged.identity);
      if (!diff.empty()) throw std::invalid_argument(out_dir + ": holds another campaign (" + diff + "): choose another --out");
    }
    claim(out_dir, "--out");
    write_campaign(out_dir, rows, modes, wall_s, histories, preparations, preparation_wall_s);
    if (cases) write_text(fs::path(out_dir) / kManifestFile, manifest_json(merged));
    if (!missing.empty()) {  // --allow-missing: the summary says what it lacks
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_text(fs::path(out_dir) / "summary.json"));
      nlohmann::ordered_json list = nlohmann::ordered_json::array();
      for (const RunKey& m : missing) list.push_back({{"case", m.index}, {"mode", m.mode}});
      j["missing_runs"] = list;
      write_text(fs::path(out_dir) / "summary.json", j.dump(2) + "\n");
    }
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 2;
  }
  const std::vector<std::string>& modes = campaign->identity.modes;
  print_table(out, read_text(fs::path(out_dir) / "summary.json"), modes);
  size_t failed = 0;
  for (const CaseRow& r : rows) failed += !r.completed;
  out << "  merged " << dirs.size() - absent.size() << " folders, " << rows.size() << " runs -> " << out_dir << "\n";
  if (!missing.empty() || !absent.empty())
    out << "  incomplete (--allow-missing): " << missing.size() << " runs missing"
        << (missing.empty() ? "" : " (" + runs_text(missing) + ")") << ", " << absent.size()
        << " folders without a campaign; summary.json lists the missing runs\n";
  if (with_plots) plots(out_dir, rows, modes, histories, out, err);
  return failed ? 1 : 0;
}

int status_mc(const std::string& dir, std::ostream& out, std::ostream& err) {
  CampaignFolder f;
  try {
    f = read_campaign_folder(dir);
    if (!f.manifest) throw std::invalid_argument(dir + ": not a campaign folder (no " + kManifestFile + ")");
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 2;
  }
  const CampaignManifest& m = *f.manifest;
  const std::vector<uint64_t> planned = m.plan.case_list();
  out << "  " << dir << ": " << m.plan.text() << " (" << planned.size() << " cases), seed " << m.identity.seed
      << ", gnc " << m.identity.version << "\n";
  const std::vector<RunKey> missing = missing_runs(m.plan, m.identity.modes, f.rows);
  size_t failed_total = 0;
  char line[160];
  for (const std::string& mode : m.identity.modes) {
    size_t done = 0, failed = 0, lost = 0;
    for (const CaseRow& r : f.rows)
      if (r.mode == mode && m.plan.contains(r.index)) (r.completed ? done : failed) += 1;
    for (const RunKey& k : missing) lost += k.mode == mode;
    std::snprintf(line, sizeof line, "  %-20s %8zu done %8zu failed %8zu missing\n", mode.c_str(), done, failed, lost);
    out << line;
    failed_total += failed;
  }
  size_t listed = 0;
  for (const CaseRow& r : f.rows)
    if (!r.completed && m.plan.contains(r.index) && listed++ < 10)
      out << "  failed: case " << r.index << " (" << r.mode << ", seed " << r.seed << "): " << r.message << "\n";
  if (!missing.empty()) out << "  missing: " << runs_text(missing) << "\n";
  if (f.torn_lines) out << "  a last line cut short (the campaign was killed while writing it) is not counted\n";
  return !missing.empty() ? 3 : failed_total ? 1 : 0;
}

int plot_mc(const std::string& dir, const std::string& out_dir, std::ostream& out, std::ostream& err) {
  std::vector<CaseRow> rows;
  std::vector<History> histories;
  try {
    const fs::path csv = fs::path(dir) / "cases.csv";
    rows = parse_cases_csv(read_text(csv), csv.string());
    histories = read_histories(dir);
    claim(out_dir, "--out");
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 2;
  }
  try {
    const std::vector<fs::path> pngs = write_campaign_plots(out_dir, rows, modes_of(rows), histories);
    for (const fs::path& p : pngs) out << "  " << p.string() << "\n";
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace gnc::campaign
