#include "gnc/campaign/campaign_cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "gnc/campaign/campaign_plots.hpp"
#include "gnc/campaign/campaign_summary.hpp"
#include "gnc/nodes/run_scenario.hpp"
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

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error(p.string() + ": cannot write");
}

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
  void finish(size_t runs, size_t cases, size_t failed) {
    const double el = elapsed();
    char buf[160];
    std::snprintf(buf, sizeof buf, "  mc  %zu runs of %zu cases in %.1f s (%.2f cases/s), %zu failed\n", runs, cases, el,
                  el > 0 ? static_cast<double>(cases) / el : 0.0, failed);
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
  char buf[200];
  std::snprintf(buf, sizeof buf, "  %-16s %-14s %9s %9s %9s %9s %9s %9s\n", "mode", "quantity", "mean", "std", "p50",
                "p95", "p99", "max");
  out << buf;
  for (const std::string& m : modes) {
    const auto& mj = j.at("modes").at(m);
    for (const char* q : {"horizontal_km", "downrange_km", "crossrange_km", "altitude_km", "velocity_mps"}) {
      const auto& s = mj.at(q);
      std::snprintf(buf, sizeof buf, "  %-16s %-14s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", m.c_str(), q,
                    s.at("mean").get<double>(), s.at("std").get<double>(), s.at("p50").get<double>(),
                    s.at("p95").get<double>(), s.at("p99").get<double>(), s.at("max").get<double>());
      out << buf;
    }
    out << "  " << m << ": " << mj.at("completed") << " completed, " << mj.at("failed") << " failed, "
        << mj.at("constraint_violations") << " constraint violations, " << mj.at("chute_q_over_limit")
        << " chute q > 550 Pa (" << mj.at("chute_q_target_over_limit") << " at the target state itself)\n";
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

// Modes in order of first appearance.
std::vector<std::string> modes_of(const std::vector<CaseRow>& rows) {
  std::vector<std::string> modes;
  for (const CaseRow& r : rows)
    if (std::find(modes.begin(), modes.end(), r.mode) == modes.end()) modes.push_back(r.mode);
  return modes;
}

}  // namespace

void write_campaign(const std::string& dir, const std::vector<CaseRow>& rows, const std::vector<std::string>& modes,
                    double wall_s, const std::vector<History>& histories) {
  fs::create_directories(dir);
  std::string csv = csv_header();
  for (const CaseRow& r : rows) csv += csv_row(r);
  write_text(fs::path(dir) / "cases.csv", csv);
  write_text(fs::path(dir) / "summary.json", campaign_summary_json(rows, modes, wall_s));
  if (!histories.empty()) write_text(fs::path(dir) / "histories.csv", histories_csv(histories));
}

int run_mc(const McOptions& o, std::ostream& out, std::ostream& err) {
  scenario::Scenario base;
  std::vector<GuidanceMode> modes;
  CampaignOptions c;
  try {
    base = nodes::load_run_scenario(o.scenario_path);
    if (o.cases == 0) throw std::invalid_argument("--cases: must be at least 1");
    c.seed = o.seed ? *o.seed : base.seed;
    if (o.transport == "in-process") c.transport = Transport::InProcess;
    else if (o.transport == "dds") c.transport = Transport::Dds;
    else throw std::invalid_argument("--transport: expected in-process or dds, got '" + o.transport + "'");
    if (o.only_case) {
      if (!o.shard.empty()) throw std::invalid_argument("--case and --shard exclude each other");
      c.cases = {*o.only_case};
    } else if (!o.shard.empty()) {
      const std::vector<std::string> in = split(o.shard, '/');
      if (in.size() != 2 || o.shard.find('/') == std::string::npos)
        throw std::invalid_argument("--shard: expected I/N, got '" + o.shard + "'");
      c.cases = shard_cases(o.cases, parse_uint(in[0], "--shard I"), parse_uint(in[1], "--shard N"));
    } else {
      c.cases = shard_cases(o.cases, 0, 1);
    }
    modes = make_modes(split(o.modes, ','), base, &err);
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
  c.bin_dir = o.bin_dir;
  c.case_hook = o.case_hook;
  if (o.write_scenarios) {
    const fs::path scenarios = fs::path(o.out_dir) / "scenarios";
    try {
      fs::create_directories(scenarios);
    } catch (const std::exception& e) {
      err << scenarios.string() << ": " << e.what() << "\n";
      return 2;
    }
    c.case_hook = [hook = o.case_hook, scenarios](uint64_t k, const std::string& mode, scenario::Scenario& s) {
      if (hook) hook(k, mode, s);
      write_text(scenarios / ("case_" + std::to_string(k) + "_" + mode + ".yaml"), scenario::dump_scenario(s));
    };
  }
  c.histories = o.histories;
  Progress progress(err);
  c.progress = [&progress](size_t done, size_t total, const CaseRow& r) {
    if (!r.completed) progress.failed(r);
    progress.update(done, total);
  };
  const CampaignRuns runs = run_campaign(base, modes, c);
  const std::vector<CaseRow>& rows = runs.rows;
  const double wall_s = progress.elapsed();
  std::vector<std::string> names;
  for (const GuidanceMode& m : modes) names.push_back(m.name);
  size_t failed = 0;
  for (const CaseRow& r : rows) failed += !r.completed;
  progress.finish(rows.size(), c.cases.size(), failed);
  try {
    write_campaign(o.out_dir, rows, names, wall_s, runs.histories);
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 2;
  }
  print_table(out, read_text(fs::path(o.out_dir) / "summary.json"), names);
  out << "  outputs    " << (fs::path(o.out_dir) / "cases.csv").string() << ", "
      << (fs::path(o.out_dir) / "summary.json").string() << "\n";
  if (o.plots) plots(o.out_dir, rows, names, runs.histories, out, err);
  return failed ? 1 : 0;
}

int merge_mc(const std::vector<std::string>& dirs, const std::string& out_dir, std::ostream& out, std::ostream& err,
             bool with_plots) {
  std::vector<CaseRow> rows;
  std::vector<History> histories;
  std::vector<std::string> modes;
  double wall_s = 0.0;
  try {
    if (dirs.empty()) throw std::invalid_argument("merge: no input folders");
    for (const std::string& d : dirs) {
      const fs::path csv = fs::path(d) / "cases.csv";
      for (const CaseRow& r : parse_cases_csv(read_text(csv), csv.string())) {
        if (std::find(modes.begin(), modes.end(), r.mode) == modes.end()) modes.push_back(r.mode);
        rows.push_back(r);
      }
      for (History& h : read_histories(d)) histories.push_back(std::move(h));
      const fs::path summary = fs::path(d) / "summary.json";
      try {
        wall_s += nlohmann::json::parse(read_text(summary)).at("wall_s").get<double>();
      } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(summary.string() + ": " + e.what());
      }
    }
    // Mode order: that of the first folder's first case (the order of --modes).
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
    write_campaign(out_dir, rows, modes, wall_s, histories);
  } catch (const std::exception& e) {
    err << e.what() << "\n";
    return 2;
  }
  print_table(out, read_text(fs::path(out_dir) / "summary.json"), modes);
  size_t failed = 0;
  for (const CaseRow& r : rows) failed += !r.completed;
  out << "  merged " << dirs.size() << " folders, " << rows.size() << " runs -> " << out_dir << "\n";
  if (with_plots) plots(out_dir, rows, modes, histories, out, err);
  return failed ? 1 : 0;
}

int plot_mc(const std::string& dir, const std::string& out_dir, std::ostream& out, std::ostream& err) {
  std::vector<CaseRow> rows;
  std::vector<History> histories;
  try {
    const fs::path csv = fs::path(dir) / "cases.csv";
    rows = parse_cases_csv(read_text(csv), csv.string());
    histories = read_histories(dir);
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
