#include "gnc/campaign/campaign_summary.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gnc/campaign/ellipse.hpp"
#include "gnc/campaign/statistics.hpp"

namespace gnc::campaign {

namespace {

const char* const kQuantities[] = {"horizontal_km", "downrange_km", "crossrange_km", "altitude_km", "velocity_mps"};

double quantity(const CaseRow& r, int q) {
  switch (q) {
    case 0: return r.miss.horizontal_km;
    case 1: return r.miss.downrange_km;
    case 2: return r.miss.crossrange_km;
    case 3: return r.miss.altitude_km;
    default: return r.velocity_error_mps;
  }
}

nlohmann::ordered_json stats_json(const Stats& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"p50", s.p50}, {"p95", s.p95}, {"p99", s.p99}, {"p997", s.p997},
          {"max", s.max}, {"normal_1s", s.normal_1s}, {"normal_2s", s.normal_2s}, {"normal_3s", s.normal_3s}};
}

// The sigma ellipse of (downrange, crossrange) [km] and the fractions of the runs inside its
// 1, 2, 3 sigma contours (a normal scatter: 0.393, 0.865, 0.989); null below 3 runs.
nlohmann::ordered_json ellipse_json(const std::vector<double>& down, const std::vector<double>& cross) {
  if (down.size() < 3) return nullptr;
  const Ellipse e = sigma_ellipse(down, cross);
  nlohmann::ordered_json j = {{"downrange_mean", e.cx}, {"crossrange_mean", e.cy}, {"cov_dd", e.sxx},
                              {"cov_cc", e.syy}, {"cov_dc", e.sxy}, {"major_1s", e.major}, {"minor_1s", e.minor},
                              {"major_angle_deg", e.angle_rad * 180.0 / 3.14159265358979323846}};
  const bool singular = !(e.sxx * e.syy - e.sxy * e.sxy > 0.0);
  for (int k = 1; k <= 3; ++k) {
    int inside = 0;
    if (!singular)
      for (size_t i = 0; i < down.size(); ++i) inside += mahalanobis(e, down[i], cross[i]) <= k;
    j["inside_" + std::to_string(k) + "s"] = singular ? nlohmann::ordered_json(nullptr)
                                                      : nlohmann::ordered_json(inside / static_cast<double>(down.size()));
  }
  return j;
}

double ratio(double a, double b) { return b != 0.0 ? a / b : 0.0; }

// Every other mode's horizontal miss against the oracle's, paired by case (both runs completed):
// the per-case ratio miss / max(oracle miss, kOracleResolutionKm) and excess miss - oracle miss,
// the ratios of the miss statistics over the same cases, and the cases a mode beat the oracle by
// more than the resolution (docs/montecarlo.md, "Oracle").
nlohmann::ordered_json oracle_ratios(const std::vector<CaseRow>& rows, const std::vector<std::string>& modes) {
  std::map<uint64_t, double> oracle;
  for (const CaseRow& r : rows)
    if (r.mode == kOracleMode && r.completed) oracle[r.index] = r.miss.horizontal_km;
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const std::string& m : modes) {
    if (m == kOracleMode) continue;
    std::vector<double> ratio_k, excess, mine, theirs;
    int better = 0;
    for (const CaseRow& r : rows) {
      if (r.mode != m || !r.completed || !oracle.count(r.index)) continue;
      const double o = oracle.at(r.index), x = r.miss.horizontal_km;
      ratio_k.push_back(x / std::max(o, kOracleResolutionKm));
      excess.push_back(x - o);
      mine.push_back(x);
      theirs.push_back(o);
      better += x < o - kOracleResolutionKm;
    }
    const Stats rk = describe(ratio_k), a = describe(mine), b = describe(theirs);
    // The excess is signed (a mode may end closer than the oracle): signed percentiles.
    const auto signed_at = [&excess](double p) { return excess.empty() ? 0.0 : percentile(excess, p); };
    out[m] = {{"paired_cases", ratio_k.size()},
              {"miss_ratio", {{"mean", rk.mean}, {"p50", rk.p50}, {"p95", rk.p95}, {"max", rk.max}}},
              {"excess_km", {{"mean", mean(excess)}, {"p50", signed_at(0.5)}, {"p95", signed_at(0.95)},
                             {"max", signed_at(1.0)}}},
              {"statistic_ratio",
               {{"mean", ratio(a.mean, b.mean)}, {"p50", ratio(a.p50, b.p50)}, {"p95", ratio(a.p95, b.p95)},
                {"p99", ratio(a.p99, b.p99)}, {"p997", ratio(a.p997, b.p997)}, {"max", ratio(a.max, b.max)}}},
              {"better_than_oracle", better}};
  }
  return out;
}

}  // namespace

std::string campaign_summary_json(const std::vector<CaseRow>& rows, const std::vector<std::string>& modes, double wall_s,
                                  const std::vector<PreparationTime>& preparations, double preparation_wall_s) {
  std::set<uint64_t> cases;
  for (const CaseRow& r : rows) {
    if (std::find(modes.begin(), modes.end(), r.mode) == modes.end())
      throw std::invalid_argument("case " + std::to_string(r.index) + ": unexpected mode " + r.mode);
    cases.insert(r.index);
  }
  nlohmann::ordered_json j;
  j["cases"] = cases.size();
  j["wall_s"] = wall_s;
  j["modes"] = nlohmann::ordered_json::object();
  std::vector<std::vector<Stats>> all;
  nlohmann::ordered_json failed = nlohmann::ordered_json::array();
  for (const std::string& m : modes) {
    std::vector<std::vector<double>> x(5);
    int n_failed = 0, violations = 0, chute = 0, chute_target = 0, chute_thesis = 0;
    std::vector<double> mach;
    double limit = 0.0;
    for (const CaseRow& r : rows) {
      if (r.mode != m) continue;
      if (!r.completed) {
        ++n_failed;
        failed.push_back({{"case", r.index}, {"mode", m}, {"seed", r.seed}, {"message", r.message}});
        continue;
      }
      for (int q = 0; q < 5; ++q) x[q].push_back(quantity(r, q));
      violations += r.constraint_violated();
      chute += r.chute_q_over_limit();
      chute_target += r.chute_q_target_over_limit();
      chute_thesis += r.chute_q_over_thesis_limit();
      mach.push_back(r.chute_mach);
      limit = std::max(limit, r.chute_q_limit_pa);
    }
    nlohmann::ordered_json mj;
    mj["completed"] = x[0].size();
    mj["failed"] = n_failed;
    std::vector<Stats> st;
    for (int q = 0; q < 5; ++q) {
      st.push_back(describe(x[q]));
      mj[kQuantities[q]] = stats_json(st.back());
    }
    mj["ellipse_km"] = ellipse_json(x[1], x[2]);
    mj["constraint_violations"] = violations;
    mj["chute_q_limit_pa"] = limit;
    mj["chute_q_over_limit"] = chute;
    mj["chute_q_target_over_limit"] = chute_target;
    mj["chute_q_over_550"] = chute_thesis;
    const Stats ms = describe(mach);
    mj["chute_mach"] = {{"p50", ms.p50}, {"p95", ms.p95}, {"max", ms.max}};
    j["modes"][m] = mj;
    all.push_back(st);
  }
  // Ratios of each later mode's statistics to the first mode's (e.g. open_loop / fixed_reference).
  nlohmann::ordered_json ratios = nlohmann::ordered_json::object();
  for (size_t m = 1; m < modes.size(); ++m) {
    nlohmann::ordered_json rj;
    for (int q = 0; q < 5; ++q) {
      const Stats& a = all[m][q];
      const Stats& b = all[0][q];
      rj[kQuantities[q]] = {{"std", ratio(a.std, b.std)}, {"p50", ratio(a.p50, b.p50)}, {"p95", ratio(a.p95, b.p95)},
                            {"p99", ratio(a.p99, b.p99)}, {"max", ratio(a.max, b.max)},
                            {"normal_2s", ratio(a.normal_2s, b.normal_2s)}};
    }
    ratios[modes[m] + "/" + modes[0]] = rj;
  }
  j["ratios"] = ratios;
  if (!preparations.empty()) {
    nlohmann::ordered_json pj = {{"wall_s", preparation_wall_s}};
    for (const std::string& m : modes) {
      std::vector<double> t;
      for (const PreparationTime& p : preparations)
        if (p.mode == m) t.push_back(p.wall_s);
      if (t.empty()) continue;
      const Stats st = describe(t);
      double sum = 0.0;
      for (double v : t) sum += v;
      pj[m] = {{"cases", t.size()}, {"sum_s", sum}, {"per_case_s", {{"mean", st.mean}, {"p50", st.p50},
                                                                      {"p95", st.p95}, {"max", st.max}}}};
    }
    j["preparation"] = pj;
  }
  if (std::find(modes.begin(), modes.end(), kOracleMode) != modes.end()) j["ratios_to_oracle"] = oracle_ratios(rows, modes);
  j["failed_runs"] = failed;
  return j.dump(2) + "\n";
}

}  // namespace gnc::campaign
