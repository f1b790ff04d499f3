#include "gnc/nodes/reference_design.hpp"

#include <cmath>

#include "gnc/guidance/attitude_loop.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/csv_loaders.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/rk4.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/sim/environment_simulation.hpp"
#include "gnc/sim/truth_rates.hpp"

namespace gnc::nodes {

namespace {
constexpr double kDeg = models::kDegToRad;
constexpr double kSampleEvery_s = 1.0;

using Ext = sim::SimState;

Eigen::Vector2d clamped(Eigen::Vector2d q, double lo, double hi) {
  for (int i = 0; i < 2; ++i) q[i] = std::fmin(hi, std::fmax(lo, q[i]));
  return q;
}
}  // namespace

trajectory_update::DesignFlight fly_design(const scenario::Scenario& s, const guidance::GuidanceModel& g,
                                           const guidance::DragTrackerConfig& lateral, double bank_start,
                                           double bank_end, bool record) {
  const models::Planet planet = sim::scenario_planet(s);
  const auto m = models::make_entry_model(planet, g.vehicle, g.atmosphere, g.aero);
  const guidance::AttitudeLoopConfig att = sim::make_attitude_config(s.attitude);
  const models::Planet energy_planet = models::Planet::guidance();  // as the navigation computes E

  scenario::Scenario nominal = s;
  nominal.perturbations = scenario::Perturbations{};
  Ext x = Ext::Zero();
  x.head<6>() = sim::entry_state(nominal);
  x[sim::kBank] = s.attitude.initial_bank_deg * kDeg;
  const double e0 = models::specific_energy(energy_planet, x[0], x[3]);
  const double ef = scenario::stop_energy_jkg(s);
  const double dt = scenario::step_s(s);
  guidance::BankSignLogic sign_logic;
  double bank_cmd = x[sim::kBank];

  const models::Vector3<double> calm = models::Vector3<double>::Zero();
  auto rates = [&](const Ext& y) { return sim::truth_rates(m, calm, att, bank_cmd, y); };

  trajectory_update::DesignFlight out;
  msg::ReferenceTrajectory& ref = out.samples;
  double last_sample_t = -1e9, last_sample_e = 1e300;
  const double t_max = s.stop.max_time_s;
  double t = 0.0, e_prev = e0;
  Ext x_prev = x;
  for (long k = 0; t <= t_max; ++k, t = k * dt) {
    const double e = models::specific_energy(energy_planet, x[0], x[3]);
    if (e <= ef || x[0] < s.stop.altitude_floor_m) {
      // Interpolate linearly to E_f between the last two steps.
      const double w = (e_prev == e || e > ef) ? 1.0 : (e_prev - ef) / (e_prev - e);
      const Ext xf = x_prev + w * (x - x_prev);
      out.reached_energy = e <= ef;
      out.terminal_velocity_mps = xf[3];
      out.miss = guidance::miss_distance({s.entry.longitude_deg * kDeg, s.entry.latitude_deg * kDeg},
                               {s.target.longitude_deg * kDeg, s.target.latitude_deg * kDeg}, s.target.altitude_m,
                               {xf[1], xf[2]}, xf[0]);
      break;
    }
    // 10 Hz guidance: bank magnitude from the profile, sign from the reversal logic.
    double f = (e0 - e) / (e0 - ef);
    f = f < 0 ? 0 : (f > 1 ? 1 : f);
    const double mag = bank_start + (bank_end - bank_start) * f;
    const double bearing = guidance::bearing_to(x[1], x[2], lateral.target_longitude_rad, lateral.target_latitude_rad);
    const double err = guidance::wrap_angle(x[5] - bearing);
    const int sign = sign_logic.update(err, guidance::deadband_half_width(lateral.deadband, x[3]));
    bank_cmd = sign * mag;
    if (record && t - last_sample_t >= kSampleEvery_s - 1e-9 && e < last_sample_e) {
      const models::StateVector<double> xs = x.head<6>();
      const models::AeroState<double> a = models::aero_state(m, xs, calm);
      trajectory_update::append_sample(ref, t, e, a.drag, a.lift, xs, x[sim::kBank]);
      last_sample_t = t;
      last_sample_e = e;
    }
    x_prev = x;
    e_prev = e;
    x = models::rk4_step([&](double, const Ext& y) { return rates(y); }, t, x, dt);
  }
  return out;
}

ReferenceDesign design_fixed_reference(const scenario::Scenario& s, const guidance::DragTrackerConfig& lateral) {
  ReferenceDesign d;
  const guidance::GuidanceModel g = make_guidance_model(s);
  const double lo = lateral.bank_min_rad, hi = lateral.bank_max_rad;
  auto residual = [&](const Eigen::Vector2d& p) {
    ++d.flights;
    const trajectory_update::DesignFlight f = fly_design(s, g, lateral, p[0], p[1], false);
    return Eigen::Vector2d(f.miss.downrange_km, f.miss.altitude_km);
  };
  // Start: the constant bank (coarse scan) with the smallest downrange miss.
  Eigen::Vector2d p(60 * kDeg, 60 * kDeg);
  double best = 1e300;
  for (double b = 20; b <= 160; b += 20) {
    const Eigen::Vector2d q(b * kDeg, b * kDeg);
    const double r = residual(q).norm();
    if (r < best) best = r, p = clamped(q, lo, hi);
  }
  const trajectory_update::BankProfileFit fit = trajectory_update::fit_bank_profile(residual, p, lo, hi, 30, 1e-3);
  d.iterations = fit.iterations;
  p = fit.p;
  const trajectory_update::DesignFlight f = fly_design(s, g, lateral, p[0], p[1], true);
  d.reference = f.samples;
  d.reference.valid = f.reached_energy && d.reference.energy_jkg.size() >= 4;
  d.reference.source = msg::ReferenceSource::Fixed;
  d.reference.reason = d.reference.valid ? "fixed reference designed" : "design flight did not reach the stop energy";
  d.reference.iterations = d.iterations;
  d.bank_start_deg = p[0] / kDeg;
  d.bank_end_deg = p[1] / kDeg;
  d.miss = f.miss;
  d.terminal_velocity_mps = f.terminal_velocity_mps;
  return d;
}

}  // namespace gnc::nodes
