#include "gnc/feedback_analysis/theta_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "gnc/feedback_law/host_clock.hpp"
#include "gnc/feedback_law/theta.hpp"

namespace gnc::feedback_analysis {

namespace {

double quantile(std::vector<double> v, double q) {  // nearest rank
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

std::string metadata_value(const std::string& metadata, const std::string& key) {
  std::istringstream s(metadata);
  std::string line;
  while (std::getline(s, line)) {
    const std::size_t at = line.find(key);
    if (at == std::string::npos) continue;
    std::size_t v = line.find_first_not_of(" \t\":", at + key.size());
    if (v == std::string::npos) continue;
    std::string value = line.substr(v);
    while (!value.empty() && (value.back() == ',' || value.back() == '"' || value.back() == ' ')) value.pop_back();
    return value;
  }
  return {};
}

// The preparation wall time in TEXT: "timing_s": {"total": ...} of a JSON report, or a line
// "prepare_wall_s: ..." of a text metadata; empty when neither is there.
std::string wall_time_in(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_discarded() && j.contains("timing_s") && j["timing_s"].contains("total") && j["timing_s"]["total"].is_number()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f", j["timing_s"]["total"].get<double>());
    return buf;
  }
  return metadata_value(text, "prepare_wall_s");
}

}  // namespace

std::string prepare_wall_time(const std::string& catalog_file, const feedback_law::Catalog& c) {
  std::ifstream report(catalog_file + ".json");
  if (report) {
    std::ostringstream text;
    text << report.rdbuf();
    const std::string t = wall_time_in(text.str());
    if (!t.empty()) return t;
  }
  return wall_time_in(c.metadata);  // catalogs prepared before the report held the wall times
}

ThetaBenchmark benchmark_theta(const feedback_law::Catalog& c, const sensitivity::ConstraintFunction& g,
                               std::size_t catalog_bytes, const ThetaBenchmarkOptions& o) {
  feedback_law::ThetaOptions to;
  to.realtime.tolerance = 0.0;
  to.realtime.check_contraction = false;
  to.realtime.check_defects = false;
  to.realtime.max_iterations = o.corrector_iterations + 1;
  feedback_law::Theta theta(c, g, to);
  feedback_law::Theta flown(c, g, feedback_law::ThetaOptions{});
  std::mt19937_64 rng(o.seed);
  const int nd = static_cast<int>(c.dense_tau.size());
  std::vector<double> total, nearest, interp, pstep, qstep, cons, flown_total, flown_iterations;
  ThetaBenchmark b;
  for (int s = 0; s < o.samples; ++s) {
    Eigen::VectorXd p = c.dense_p.col(static_cast<Eigen::Index>(rng() % static_cast<unsigned long long>(nd)));
    for (int j = 0; j < c.np; ++j) {
      const double u = static_cast<double>(rng() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
      p[j] += u * o.relative_perturbation * std::max(std::fabs(p[j]), 1e-2);
    }
    const sensitivity::RealtimeClock clock = o.cpu_time ? feedback_law::thread_cpu_clock() : feedback_law::host_clock();
    const feedback_law::ThetaResult& f = flown.update(p, clock);
    flown_total.push_back(1e3 * f.timings.total);
    flown_iterations.push_back(f.iterations);
    if (f.valid) ++b.flown_valid;
    const feedback_law::ThetaResult& r = theta.update(p, clock);
    if (r.iterations == o.corrector_iterations) ++b.full_iteration_samples;
    total.push_back(1e3 * r.timings.total);
    nearest.push_back(1e3 * r.timings.nearest_search);
    interp.push_back(1e3 * r.timings.interpolation);
    pstep.push_back(1e3 * r.timings.p_step);
    qstep.push_back(1e3 * r.timings.q_step);
    cons.push_back(1e3 * r.timings.constraints);
  }
  b.samples = o.samples;
  b.corrector_iterations = o.corrector_iterations;
  b.update_median_ms = quantile(total, 0.5);
  b.update_p99_ms = quantile(total, 0.99);
  b.nearest_search_ms = quantile(nearest, 0.5);
  b.interpolation_ms = quantile(interp, 0.5);
  b.p_step_ms = quantile(pstep, 0.5);
  b.q_step_ms = quantile(qstep, 0.5);
  b.constraints_ms = quantile(cons, 0.5);
  b.flown_median_ms = quantile(flown_total, 0.5);
  b.flown_p99_ms = quantile(flown_total, 0.99);
  b.flown_max_ms = quantile(flown_total, 1.0);
  b.flown_iterations_median = static_cast<int>(quantile(flown_iterations, 0.5));
  b.flown_iterations_max = static_cast<int>(quantile(flown_iterations, 1.0));
  for (double k : flown_iterations) b.flown_iterations_mean += k / static_cast<double>(flown_iterations.size());
  b.catalog_bytes = catalog_bytes;
  b.references = c.lp();
  b.nz = c.nz();
  for (const feedback_law::Reference& r : c.references) b.na_max = std::max(b.na_max, r.data.na());
  b.np = c.np;
  b.dense_points = nd;
  b.problem = c.problem;
  b.cpu_time = o.cpu_time;
  return b;
}

std::string to_text(const ThetaBenchmark& b) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "Theta update (Algorithm 3), %s: %d references, nz %d, na <= %d, np %d, |T_dense| %d\n"
                "catalog size: %zu bytes (%.2f MB)\n"
                "gnc prepare wall time: %s\n"
                "%d samples, %s\n"
                "fixed work, %d corrector iterations each (%d ran all of them):\n"
                "  update: median %.4f ms, p99 %.4f ms\n"
                "  breakdown (medians, ms): nearest search %.4f, sensitivity interpolation %.4f, p-step %.4f, "
                "q-step %.4f, constraint evaluation G(z,p) %.4f\n"
                "as flown (tolerance 1e-6, criteria of Section 5.5.3, at most 15 iterates; same samples):\n"
                "  update: median %.4f ms, p99 %.4f ms, max %.4f ms\n"
                "  corrector iterations: median %d, mean %.2f, max %d; converged %d of %d\n",
                b.problem.c_str(), b.references, b.nz, b.na_max, b.np, b.dense_points, b.catalog_bytes,
                static_cast<double>(b.catalog_bytes) / 1e6,
                b.prepare_wall_time.empty() ? "not recorded (no gnc prepare report CATALOG.json beside the catalog)" : (b.prepare_wall_time + " s").c_str(),
                b.samples, b.cpu_time ? "thread CPU time" : "wall-clock time", b.corrector_iterations,
                b.full_iteration_samples, b.update_median_ms, b.update_p99_ms, b.nearest_search_ms,
                b.interpolation_ms, b.p_step_ms, b.q_step_ms, b.constraints_ms, b.flown_median_ms, b.flown_p99_ms,
                b.flown_max_ms, b.flown_iterations_median, b.flown_iterations_mean, b.flown_iterations_max,
                b.flown_valid, b.samples);
  return buf;
}

std::string to_json(const ThetaBenchmark& b) {
  nlohmann::json j;
  j["problem"] = b.problem;
  j["samples"] = b.samples;
  j["corrector_iterations"] = b.corrector_iterations;
  j["full_iteration_samples"] = b.full_iteration_samples;
  j["clock"] = b.cpu_time ? "thread_cpu" : "wall";
  j["update_median_ms"] = b.update_median_ms;
  j["update_p99_ms"] = b.update_p99_ms;
  j["breakdown_ms"] = {{"nearest_search", b.nearest_search_ms},
                       {"interpolation", b.interpolation_ms},
                       {"p_step", b.p_step_ms},
                       {"q_step", b.q_step_ms},
                       {"constraints", b.constraints_ms}};
  j["flown"] = {{"update_median_ms", b.flown_median_ms},
                {"update_p99_ms", b.flown_p99_ms},
                {"update_max_ms", b.flown_max_ms},
                {"iterations_median", b.flown_iterations_median},
                {"iterations_mean", b.flown_iterations_mean},
                {"iterations_max", b.flown_iterations_max},
                {"converged", b.flown_valid}};
  j["catalog_bytes"] = b.catalog_bytes;
  j["references"] = b.references;
  j["nz"] = b.nz;
  j["na_max"] = b.na_max;
  j["np"] = b.np;
  j["dense_points"] = b.dense_points;
  if (!b.prepare_wall_time.empty()) j["prepare_wall_s"] = std::stod(b.prepare_wall_time);
  return j.dump(2) + "\n";
}

}  // namespace gnc::feedback_analysis
