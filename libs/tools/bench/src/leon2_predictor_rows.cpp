#include "leon2_predictor_rows.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "gnc/bridge/guest_image.hpp"
#include "gnc/bridge/guest_session.hpp"
#include "gnc/bridge/tracker_setup.hpp"
#include "gnc/bridge/update_setup.hpp"
#include "gnc/feedback_law/host_clock.hpp"
#include "gnc/msg/reference_sample.hpp"
#include "gnc/nodes/predictor_config_factory.hpp"
#include "gnc/scenario/derived.hpp"
#include "leon2_tools.hpp"

namespace gnc::bench::detail {

namespace {

// The estimates of the re-plans: the states of the first plan at 40, 55, 70, ... s with the EKF
// drag and lift factors of a denser, less lifting atmosphere (the corrector has work to do), on
// the update slots k = n period.
std::vector<msg::NavEstimate> update_states(const msg::ReferenceTrajectory& plan, int n, std::uint32_t period_ticks) {
  std::vector<msg::NavEstimate> v;
  for (int k = 0; k < n; ++k) {
    const std::size_t i = std::min<std::size_t>(40 + 15 * static_cast<std::size_t>(k), plan.time_s.size() - 1);
    msg::NavEstimate e = msg::estimate_at(plan, i);
    e.tick = static_cast<std::uint32_t>(k + 1) * period_ticks;
    e.drag_factor = 1.10;
    e.lift_factor = 0.95;
    v.push_back(e);
  }
  return v;
}

}  // namespace

PredictorRows predictor_rows(scenario::Scenario s, int updates) {
  s.guidance.trajectory_update.mode = scenario::UpdateMode::PredictorCorrector;
  const std::uint32_t period = scenario::update_period_ticks(s);
  trajectory_update::PredictorCorrector host(nodes::predictor_config(s), nodes::predictor_corrector_options(s));
  const std::vector<msg::NavEstimate> states = update_states(host.initial().reference, updates, period);
  // Host: thread CPU time of each update, in sequence (each warm-started from the last plan).
  std::vector<double> host_us;
  std::vector<int> iterations, flights;
  for (const msg::NavEstimate& e : states) {
    const double t0 = feedback_law::thread_cpu_seconds(nullptr);
    const trajectory_update::PredictorPlan p = host.update(e);
    host_us.push_back(1e6 * (feedback_law::thread_cpu_seconds(nullptr) - t0));
    iterations.push_back(p.iterations);
    flights.push_back(p.flights + 1);  // the corrector's flights and the recorded one
  }
  // Guest: the same set-up and updates, one counted interval per UpdateRequest.
  bridge::GuestCommand c = bridge::guest_command(bridge::GuestMode::User);
  bridge::check_guest(c);
  const std::string counts =
      (std::filesystem::temp_directory_path() / ("gnc_bench_leon2_pc_" + std::to_string(::getpid()) + ".txt")).string();
  c.extra = {"-plugin", icount_plugin_arg(c.image, counts)};
  std::uint32_t heap = 0;
  {
    bridge::GuestSession g(bridge::start_guest(c), 120.0);
    g.handshake(bridge::make_tracker_setup(s));
    g.setup_predictor(bridge::make_predictor_setup(s, wire::PredictorRole::Planner));
    for (std::size_t k = 0; k < states.size(); ++k) {
      const wire::UpdateReply r = g.update(wire::UpdateRequest{states[k].tick, states[k]});
      if (r.reference.iterations != iterations[k])
        throw std::runtime_error("predictor-corrector: the guest's re-plan took another number of iterations than the host's");
    }
    heap = g.stats().guest.heap_bytes;
    if (!g.link().finish(30.0)) throw std::runtime_error("the guest did not exit at the end of its input");
  }
  const std::vector<std::pair<double, double>> all = counted_intervals(counts);
  std::filesystem::remove(counts);
  if (all.size() < states.size()) throw std::runtime_error("predictor-corrector: fewer counted intervals than updates");
  const std::vector<std::pair<double, double>> guest(all.end() - static_cast<std::ptrdiff_t>(states.size()), all.end());
  double ins = 0.0, us = 0.0, host_mean = 0.0;
  std::size_t slowest = 0;
  for (std::size_t k = 0; k < guest.size(); ++k) {
    ins += guest[k].first / guest.size();
    us += guest[k].second / guest.size();
    host_mean += host_us[k] / guest.size();
    if (guest[k].second > guest[slowest].second) slowest = k;
  }
  std::ostringstream note, worst;
  note << "mean of " << states.size() << " re-plans (" << *std::min_element(iterations.begin(), iterations.end()) << " to "
       << *std::max_element(iterations.begin(), iterations.end()) << " iterations, "
       << std::accumulate(flights.begin(), flights.end(), 0) << " predicted flights); also the hybrid's fallback";
  worst << iterations[slowest] << " iterations, " << flights[slowest] << " predicted flights";
  PredictorRows r;
  r.rows = {{"Predictor-corrector update (frame in, re-plan, frame out)", host_mean, ins, us / 1e3, -1.0, note.str()},
            {"Predictor-corrector update, slowest", host_us[slowest], guest[slowest].first, guest[slowest].second / 1e3,
             -1.0, worst.str()}};
  std::ostringstream summary;
  summary << "predictor-corrector: " << c.image << ", step " << s.guidance.trajectory_update.predictor_corrector.step_s
          << " s, estimates with drag factor 1.10, lift factor 0.95; guest heap " << heap << " bytes";
  r.summary = summary.str();
  return r;
}

}  // namespace gnc::bench::detail
