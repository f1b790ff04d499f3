#include "gnc/nodes/reference_design.hpp"

#include <cmath>

#include <Eigen/LU>

#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/csv_loaders.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/rk4.hpp"
#include "gnc/nodes/guidance_model_factory.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/sim/attitude_loop.hpp"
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

void append_sample(msg::ReferenceTrajectory& ref, double t, double e, double drag, double lift,
                   const models::StateVector<double>& x, double bank) {
  ref.time_s.push_back(t);
  ref.energy_jkg.push_back(e);
  ref.drag_mps2.push_back(drag);
  ref.lod_vertical.push_back(lift / drag * std::cos(bank));
  ref.altitude_m.push_back(x[0]);
  ref.longitude_rad.push_back(x[1]);
  ref.latitude_rad.push_back(x[2]);
  ref.velocity_mps.push_back(x[3]);
  ref.flight_path_rad.push_back(x[4]);
  ref.heading_rad.push_back(x[5]);
  ref.bank_rad.push_back(guidance::wrap_angle(bank));
}

DesignFlight fly_design(const scenario::Scenario& s, const guidance::GuidanceModel& g,
                        const guidance::DragTrackerConfig& lateral, double bank_start, double bank_end,
                        bool record) {
  models::Planet planet = models::Planet::simulation();
  planet.rotation = s.planet.rotation;
  planet.j2_on = s.planet.j2;
  const auto m = models::make_entry_model(planet, g.vehicle, g.atmosphere, g.aero);
  const sim::AttitudeLoopConfig att = sim::make_attitude_config(s.attitude);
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

  DesignFlight out;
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
      append_sample(ref, t, e, a.drag, a.lift, xs, x[sim::kBank]);
      last_sample_t = t;
      last_sample_e = e;
    }
    x_prev = x;
    e_prev = e;
    x = models::rk4_step([&](double, const Ext& y) { return rates(y); }, t, x, dt);
  }
  return out;
}

BankProfileFit fit_bank_profile(const BankResidual& residual, Eigen::Vector2d p, double lo, double hi,
                                int max_iterations, double tolerance, const Eigen::Vector2d& weight) {
  BankProfileFit fit;
  Eigen::Vector2d raw = residual(p), r = weight.cwiseProduct(raw);  // r: weighted
  double lambda = 1e-3;
  const double h = 0.2 * kDeg;
  for (fit.iterations = 0; fit.iterations < max_iterations && raw.norm() > tolerance; ++fit.iterations) {
    Eigen::Matrix2d J;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d q = p;
      q[i] += (q[i] + h > hi) ? -h : h;
      J.col(i) = (weight.cwiseProduct(residual(q)) - r) / (q[i] - p[i]);
    }
    // Active set: a parameter at its bound whose descent direction points out of [lo, hi] is
    // held there and the step is taken in the other one alone (the clamped full step would
    // mostly be refused, and the fit would creep along the bound).
    const Eigen::Vector2d g = J.transpose() * r;  // gradient of |r|^2 / 2
    Eigen::Vector2d free(1.0, 1.0);
    for (int i = 0; i < 2; ++i)
      if ((p[i] <= lo && g[i] > 0.0) || (p[i] >= hi && g[i] < 0.0)) free[i] = 0.0;
    if (free.isZero()) break;  // a corner of the box that no descent leaves
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix2d A = J.transpose() * J;
      A.diagonal() *= 1.0 + lambda;  // Marquardt's scaling
      Eigen::Vector2d step;
      if (free.sum() == 2.0) {
        step = -A.inverse() * g;
      } else {
        const int i = free[0] == 1.0 ? 0 : 1;
        step = Eigen::Vector2d::Zero();
        step[i] = -g[i] / A(i, i);
      }
      const Eigen::Vector2d pn = clamped(p + step, lo, hi);
      const Eigen::Vector2d rawn = residual(pn), rn = weight.cwiseProduct(rawn);
      if (rn.norm() < r.norm()) {
        p = pn, r = rn, raw = rawn, lambda = std::fmax(lambda / 10, 1e-9), improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  fit.p = p;
  fit.r = raw;
  return fit;
}

ReferenceDesign design_fixed_reference(const scenario::Scenario& s, const guidance::DragTrackerConfig& lateral) {
  ReferenceDesign d;
  const guidance::GuidanceModel g = make_guidance_model(s);
  const double lo = lateral.bank_min_rad, hi = lateral.bank_max_rad;
  auto residual = [&](const Eigen::Vector2d& p) {
    ++d.flights;
    const DesignFlight f = fly_design(s, g, lateral, p[0], p[1], false);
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
  const BankProfileFit fit = fit_bank_profile(residual, p, lo, hi, 30, 1e-3);
  d.iterations = fit.iterations;
  p = fit.p;
  const DesignFlight f = fly_design(s, g, lateral, p[0], p[1], true);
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
