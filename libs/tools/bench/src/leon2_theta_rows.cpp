#include "leon2_theta_rows.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "gnc/bench/theta_on_guest.hpp"
#include "gnc/bridge/tracker_setup.hpp"
#include "gnc/bridge/update_setup.hpp"
#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/feedback_law/catalog_file.hpp"
#include "gnc/feedback_law/host_clock.hpp"
#include "gnc/nodes/run_scenario.hpp"

namespace gnc::bench::detail {

namespace {

feedback_law::ThetaOptions fixed_work(int iterations) {  // as gnc bench guidance
  feedback_law::ThetaOptions o;
  o.realtime.tolerance = 0.0;
  o.realtime.check_contraction = false;
  o.realtime.check_defects = false;
  o.realtime.max_iterations = iterations + 1;
  return o;
}

void add(feedback_law::ThetaTimings& a, const feedback_law::ThetaTimings& b, double w) {
  a.nearest_search += w * b.nearest_search;
  a.interpolation += w * b.interpolation;
  a.p_step += w * b.p_step;
  a.q_step += w * b.q_step;
  a.constraints += w * b.constraints;
  a.total += w * b.total;
}

// The update as the trajectory update flies it (ThetaOptions{}: tolerance 1e-6, the criteria of
// Section 5.5.3, at most 15 iterates), on the same samples: the median and the slowest sample.
void add_flown_rows(ThetaGuestInput in, const feedback_law::Catalog& c, const sensitivity::ConstraintFunction& g,
                    std::vector<Leon2BenchRow>& rows) {
  in.as_flown = true;
  const ThetaGuestRun run = run_theta_on_guest(in, true);
  feedback_law::Theta theta(c, g, feedback_law::ThetaOptions{});
  struct Sample {
    double host_us, instructions, us;
    int iterations;
    bool valid;
  };
  std::vector<Sample> v;
  int valid = 0;
  for (std::size_t k = 0; k < in.samples.size(); ++k) {
    Sample s{0.0, 0.0, 0.0, run.iterations[k], run.valid[k]};
    const int passes = 3;
    for (int i = 0; i < passes; ++i) s.host_us += 1e6 / passes * theta.update(in.samples[k], feedback_law::thread_cpu_clock()).timings.total;
    if (theta.update(in.samples[k]).iterations != s.iterations)
      throw std::runtime_error("as flown: the host update took another number of corrector iterations than the guest");
    for (std::size_t i = 0; i < run.instructions[k].size(); ++i) {
      s.instructions += run.instructions[k][i];
      s.us += run.time_us[k][i];
    }
    valid += s.valid ? 1 : 0;
    v.push_back(s);
  }
  std::sort(v.begin(), v.end(), [](const Sample& a, const Sample& b) { return a.us < b.us; });
  const Sample& median = v[(v.size() - 1) / 2];
  const Sample& slowest = v.back();
  auto describe = [&](const Sample& s) {
    std::ostringstream o;
    o << s.iterations << " corrector iterations, " << (s.valid ? "converged" : "not converged") << "; " << valid << " of "
      << v.size() << " samples converged";
    return o.str();
  };
  rows.push_back({"Whole update as flown, median sample", median.host_us, median.instructions, median.us / 1e3, -1.0,
                  describe(median)});
  rows.push_back({"Whole update as flown, slowest sample", slowest.host_us, slowest.instructions, slowest.us / 1e3, -1.0,
                  describe(slowest)});
}

}  // namespace

ThetaRows theta_rows(const std::string& scenario_path, const std::string& catalog_path, int samples) {
  const int iterations = 15;
  const feedback_law::Catalog c = feedback_law::read_catalog_file(catalog_path);
  ThetaGuestInput in;
  in.catalog_path = catalog_path;
  in.corrector_iterations = iterations;
  in.samples = theta_samples(c, samples);
  if (c.problem.rfind("mars_entry/time/", 0) == 0) {
    const scenario::Scenario s = nodes::load_run_scenario(scenario_path);
    wire::TrackerSetup setup = bridge::make_tracker_setup(s);
    // The bench guest builds the entry problem on the TrackerSetup's planet: the guidance guest's.
    setup.planet = wire::entry_problem_planet(
        setup.planet, bridge::make_update_setup(s, catalog_path, wire::CatalogSource::Link, 0));
    in.setup = wire::encode(setup);
    in.target_velocity = s.target.velocity_mps;  // nodes::make_entry_problem
  }
  const std::unique_ptr<sensitivity::ConstraintFunction> g = feedback_analysis::constraints_for(c, {scenario_path});
  feedback_law::Theta theta(c, *g, fixed_work(iterations));

  const ThetaGuestRun run = run_theta_on_guest(in, true);
  // Host: thread CPU time, mean over the samples (3 passes).
  feedback_law::ThetaTimings host, ins, us;
  const int passes = 3;
  for (int k = 0; k < passes; ++k)
    for (const Eigen::VectorXd& p : in.samples) add(host, theta.update(p, feedback_law::thread_cpu_clock()).timings, 1e6 / (passes * samples));
  double max_rel = 0.0, whole_ins = 0.0, whole_us = 0.0;
  for (std::size_t k = 0; k < in.samples.size(); ++k) {
    const Eigen::VectorXd& z = theta.update(in.samples[k]).z();
    max_rel = std::max(max_rel, (run.z[k] - z).cwiseAbs().maxCoeff() / std::max(1.0, z.cwiseAbs().maxCoeff()));
    add(ins, replay_parts(theta, in.samples[k], run.instructions[k]), 1.0 / samples);
    add(us, replay_parts(theta, in.samples[k], run.time_us[k]), 1.0 / samples);
    for (std::size_t i = 0; i < run.instructions[k].size(); ++i) {  // the whole call, marker to marker
      whole_ins += run.instructions[k][i] / samples;
      whole_us += run.time_us[k][i] / samples;
    }
  }
  // The thesis's rows are per call: 6 + 350 + 3 + 15 x (9 + 33) = 989 ms. Per q-step and per G
  // evaluation here too (Algorithm 1 evaluates G once per iterate: iterations + 1 times).
  const double nq = iterations, ng = iterations + 1;
  const std::string note = "mean of " + std::to_string(samples) + " samples";
  auto per = [&](double total, double n, const char* what) {
    std::ostringstream o;
    o << note << "; per " << what << " (x" << n << ": " << total << " ms)";
    return o.str();
  };
  ThetaRows t;
  t.rows = {{"Nearest parameter search", host.nearest_search, ins.nearest_search, us.nearest_search / 1e3, 6.0, note},
            {"Sensitivity interpolation", host.interpolation, ins.interpolation, us.interpolation / 1e3, 350.0, note},
            {"p-step (5.13b)", host.p_step, ins.p_step, us.p_step / 1e3, 3.0, note},
            {"q-step (5.15), one iteration", host.q_step / nq, ins.q_step / nq, us.q_step / 1e3 / nq, 9.0,
             per(us.q_step / 1e3, nq, "iteration")},
            {"G(z,p), one evaluation", host.constraints / ng, ins.constraints / ng, us.constraints / 1e3 / ng, 33.0,
             per(us.constraints / 1e3, ng, "evaluation")},
            {"Whole update, 15 corrector iterations", host.total, whole_ins, whole_us / 1e3, 989.0, note}};
  add_flown_rows(in, c, *g, t.rows);
  std::ostringstream s;
  s << "catalog " << catalog_path << ": " << run.catalog_bytes << " bytes, " << c.references.size() << " references, "
    << (c.references.front().data.mu0.size() ? "with" : "without") << " multipliers; guest heap " << run.heap_decoded
    << " bytes after decoding, " << run.heap_end << " at the end; guest z vs host: max relative difference " << max_rel;
  t.summary = s.str();
  return t;
}

}  // namespace gnc::bench::detail
