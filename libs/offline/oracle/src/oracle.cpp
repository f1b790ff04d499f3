#include "gnc/oracle/oracle.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "gnc/ocp/models_scalar.hpp"
#include "gnc/ocp/ocp_nlp.hpp"
#include "gnc/oracle/command.hpp"

namespace gnc::oracle {

namespace {

using Nlp = ocp::OcpNlp<OracleProblem>;
using X = Eigen::Matrix<double, kNumStates, 1>;

constexpr double kMinDuration = 60.0, kMaxDuration = 1000.0;  // [s]
constexpr double kFloorMargin = 500.0;                         // [m] above the altitude floor at the end
constexpr double kHoldAfterEnd = 30.0;                         // [s] of commands beyond the plan's end
constexpr double kScanStep = 0.5;                              // [s] RK4 step of the start flights
constexpr double kRampTime = 20.0;                             // [s] of the start's roll to its constant bank

sensitivity::Layout make_layout(const std::vector<double>& tau, int arcs) {
  sensitivity::Layout L;
  L.nx = kNumStates;
  L.nu = 1;
  L.nc = kNumPath;
  L.n_initial = OracleProblem::n_initial;
  L.n_final = OracleProblem::n_final;
  L.free_duration = true;
  L.tau = tau;
  L.nodes = sensitivity::shooting_nodes(L.lu(), arcs);
  const std::string e = L.validate();
  if (!e.empty()) throw std::invalid_argument("oracle layout: " + e);
  return L;
}

Nlp make_nlp(const OracleProblem& pb, const sensitivity::Layout& L, const Eigen::VectorXd& p) {
  Nlp nlp(pb, L, p);
  nlp.set_control_bounds(0, -pb.accel_max(), pb.accel_max());
  nlp.set_state_bounds(kXSigmaRate, -pb.rate_max(), pb.rate_max());
  nlp.set_state_bounds(kXSigma, -3.0 * models::kPi, 3.0 * models::kPi);  // a representation bound, never active
  nlp.set_state_bounds(kXH, pb.world().altitude_floor_m, Nlp::kInf);
  nlp.set_bound(L.x(L.lx() - 1, kXH), pb.world().altitude_floor_m + kFloorMargin, Nlp::kInf);
  nlp.set_duration_bounds(kMinDuration, kMaxDuration);
  return nlp;
}

Eigen::VectorXd aim(double lon, double lat) {
  Eigen::VectorXd p(kNumParams);
  p[kAimLon] = lon;
  p[kAimLat] = lat;
  return p;
}

// The problem's dynamics in time with the bank acceleration u(t), RK4 from the entry, until the
// stop energy (end point interpolated in energy), the altitude floor or kMaxDuration. Returns the
// time of the end and its state.
template <class Accel>
std::pair<double, X> fly_rk4(const OracleProblem& pb, const Accel& accel) {
  const World& w = pb.world();
  X x;
  x.head<6>() = w.entry;
  x[kXSigma] = w.initial_bank_rad;
  x[kXSigmaRate] = 0.0;
  const Eigen::VectorXd p = aim(w.target_longitude_rad, w.target_latitude_rad);
  auto f = [&](const X& s, double t) {
    X d;
    const double u = accel(t);
    pb.dynamics(s.data(), &u, p.data(), d.data());
    return d;
  };
  auto energy = [](const X& s) { return models::specific_energy(models::Planet{}, s[kXH], s[kXV]); };
  const double h = kScanStep;
  for (double t = 0.0; t < kMaxDuration; t += h) {
    const X k1 = f(x, t), k2 = f(x + 0.5 * h * k1, t + 0.5 * h), k3 = f(x + 0.5 * h * k2, t + 0.5 * h),
            k4 = f(x + h * k3, t + h);
    const X xn = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const double e0 = energy(x), e1 = energy(xn);
    if (e1 <= w.stop_energy_jkg) {
      const double a = (e0 - w.stop_energy_jkg) / (e0 - e1);
      return {t + a * h, x + a * (xn - x)};
    }
    if (xn[kXH] < w.altitude_floor_m || !xn.allFinite()) return {t + h, xn};
    x = xn;
  }
  return {kMaxDuration, x};
}

double central_angle(double lon1, double lat1, double lon2, double lat2) {
  const double s = std::sin(0.5 * (lat2 - lat1)), t = std::sin(0.5 * (lon2 - lon1));
  return 2.0 * std::asin(std::sqrt(std::fmin(1.0, s * s + std::cos(lat1) * std::cos(lat2) * t * t)));
}

// A roll from the initial bank to `bank` in kRampTime (constant acceleration, then the opposite),
// then held: the bank acceleration at t.
struct Ramp {
  double a = 0.0;
  double operator()(double t) const {
    const double half = 0.5 * kRampTime;
    return t < half ? a : (t < kRampTime ? -a : 0.0);
  }
};
Ramp ramp_to(const World& w, double bank) { return {(bank - w.initial_bank_rad) / (0.25 * kRampTime * kRampTime)}; }

// The controls of `start` sampled on the grid of duration td at the same times (the start's bank
// profile in time, its acceleration zero beyond its end).
Eigen::MatrixXd controls_in_time(const sensitivity::Layout& L, const BankProfile& profile, double td) {
  Eigen::MatrixXd U(L.lu(), 1);
  for (int i = 0; i < L.lu(); ++i) {
    const double t = L.tau[i] * td;
    U(i, 0) = t < profile.end_s() ? profile.at(t).accel : 0.0;
  }
  return U;
}

BankProfile profile_of(const sensitivity::Layout& L, const Eigen::VectorXd& z, double sigma0) {
  std::vector<double> t(L.lu()), a(L.lu());
  const double td = z[L.td()];
  for (int i = 0; i < L.lu(); ++i) {
    t[i] = L.tau[i] * td;
    a[i] = z[L.u(i, 0)];
  }
  return BankProfile(t, a, sigma0, 0.0);
}

Solution finish(const OracleProblem& pb, Nlp& nlp, const ocp::SolverOptions& options, const Eigen::VectorXd& p) {
  nlp.enable_scaling(1.0);
  const ocp::NlpSolution r = ocp::solve(nlp, options);
  Solution s;
  s.success = r.success;
  s.status = r.status_name;
  s.iterations = r.iterations;
  s.tau = nlp.layout().tau;
  s.z = r.z;
  s.duration_s = r.z[nlp.layout().td()];
  s.aim_longitude_rad = p[kAimLon];
  s.aim_latitude_rad = p[kAimLat];
  const Eigen::MatrixXd X = nlp.transcription().integrated_states(r.z, p);
  s.planned_longitude_rad = X(X.rows() - 1, kXLon);
  s.planned_latitude_rad = X(X.rows() - 1, kXLat);
  (void)pb;
  return s;
}

bool better(const Flight& a, const Flight& b, const World& w) {
  if (a.acceptable(w) != b.acceptable(w)) return a.acceptable(w);
  if (a.reached != b.reached) return a.reached;
  return a.miss.horizontal_km < b.miss.horizontal_km;
}

// The start's bank profile mirrored about the initial bank (every bank acceleration negated): the
// same energy management with the other lateral sense (solve reads only a start's controls and
// duration).
Solution mirrored(const Solution& s, const OracleOptions& o) {
  const sensitivity::Layout L = make_layout(s.tau, o.arcs);
  Solution m = s;
  for (int i = 0; i < L.lu(); ++i) m.z[L.u(i, 0)] = -m.z[L.u(i, 0)];
  return m;
}

}  // namespace

ocp::SolverOptions OracleOptions::default_solver() {
  ocp::SolverOptions o;
  o.tol = 1e-6;
  o.constr_viol_tol = 1e-6;
  o.dual_inf_tol = 1e-4;
  o.max_iter = 150;
  o.acceptable_tol = 1e-4;
  o.acceptable_iter = 3;
  o.use_scaling = true;
  return o;
}

Solution solve_nominal(const World& w, const OracleOptions& o) {
  const OracleProblem pb(w, o.weights);
  const sensitivity::Layout L = make_layout(sensitivity::equidistant_grid(o.grid_points), o.arcs);
  // Start: the constant bank (after a roll from the initial bank) whose flight ends closest.
  double best_bank = 0.0, best_d = std::numeric_limits<double>::infinity(), best_t = 0.0;
  for (int deg = -160; deg <= 160; deg += 10) {
    const double bank = deg * models::kDegToRad;
    const auto [t, x] = fly_rk4(pb, ramp_to(w, bank));
    if (!(x[kXH] >= w.altitude_floor_m) || t >= kMaxDuration) continue;
    const double d = central_angle(x[kXLon], x[kXLat], w.target_longitude_rad, w.target_latitude_rad);
    if (d < best_d) best_d = d, best_bank = bank, best_t = t;
  }
  if (!std::isfinite(best_d)) throw std::runtime_error("oracle: no constant-bank flight reaches the stop energy");
  const Ramp r = ramp_to(w, best_bank);
  Eigen::MatrixXd U(L.lu(), 1);
  for (int i = 0; i < L.lu(); ++i) U(i, 0) = r(L.tau[i] * best_t);
  const Eigen::VectorXd p = aim(w.target_longitude_rad, w.target_latitude_rad);
  Nlp nlp = make_nlp(pb, L, p);
  X x0;
  x0.head<6>() = w.entry;
  x0[kXSigma] = w.initial_bank_rad;
  x0[kXSigmaRate] = 0.0;
  nlp.set_start_from_controls(U, x0, best_t);
  return finish(pb, nlp, o.solver, p);
}

Solution solve(const World& w, const Solution& start, double aim_lon, double aim_lat, const OracleOptions& o) {
  const OracleProblem pb(w, o.weights);
  const sensitivity::Layout L = make_layout(start.tau, o.arcs);
  if (start.z.size() != L.nz())
    throw std::invalid_argument("oracle: the start has " + std::to_string(start.z.size()) + " variables, the layout of " +
                                std::to_string(o.arcs) + " arcs " + std::to_string(L.nz()));
  const Eigen::VectorXd p = aim(aim_lon, aim_lat);
  Nlp nlp = make_nlp(pb, L, p);
  // The start's bank profile flown in this world from its entry, until the stop energy.
  const BankProfile profile = profile_of(L, start.z, w.initial_bank_rad);
  const double td = std::clamp(fly_rk4(pb, [&](double t) { return t < profile.end_s() ? profile.at(t).accel : 0.0; })
                                   .first,
                               kMinDuration, kMaxDuration);
  X x0;
  x0.head<6>() = w.entry;
  x0[kXSigma] = w.initial_bank_rad;
  x0[kXSigmaRate] = 0.0;
  nlp.set_start_from_controls(controls_in_time(L, profile, td), x0, td);
  return finish(pb, nlp, o.solver, p);
}

std::vector<scenario::BankPoint> schedule_of(const World& w, const Solution& s, const OracleOptions& o) {
  const sensitivity::Layout L = make_layout(s.tau, o.arcs);
  return command_schedule(profile_of(L, s.z, w.initial_bank_rad), w.attitude, w.step_s,
                          s.duration_s + kHoldAfterEnd);
}

std::string Plan::note() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "oracle: %s, %d solves, %d Ipopt iterations, flown %.3f km%s", status.c_str(),
                solves, iterations, flight.miss.horizontal_km,
                fallback ? " (the fallback schedule)" : mirrored ? " (from the mirrored start)" : "");
  return buf;
}

Plan plan(const World& w, const Solution& nominal, const OracleOptions& o,
          const std::vector<scenario::BankPoint>* fallback) {
  Plan best;
  // Flies a solution, keeps it when its flight is the best so far; returns the flight.
  auto fly_and_keep = [&](const Solution& s, bool from_mirror) {
    std::vector<scenario::BankPoint> sched = schedule_of(w, s, o);
    const Flight f = fly(w, sched);
    ++best.solves;
    best.iterations += s.iterations;
    if (best.solves == 1 || better(f, best.flight, w)) {
      best.schedule = std::move(sched);
      best.flight = f;
      best.status = s.status;
      best.mirrored = from_mirror;
    }
    return f;
  };
  auto done = [&](const Flight& f) { return f.acceptable(w) && f.miss.horizontal_km < o.aim_tolerance_km; };
  // 1. The two starts: the nominal, and its mirror image when the first does not already end at the target.
  Solution s = solve(w, nominal, w.target_longitude_rad, w.target_latitude_rad, o);
  Flight f = fly_and_keep(s, false);
  bool from_mirror = false;
  if (!done(f)) {
    const Solution m = solve(w, mirrored(nominal, o), w.target_longitude_rad, w.target_latitude_rad, o);
    const Flight fm = fly_and_keep(m, true);
    if (better(fm, f, w)) s = m, f = fm, from_mirror = true;
  }
  // 2. Aiming from the better one: the aim point moved by the flown end point's error against the plan's.
  double aim_lon = w.target_longitude_rad, aim_lat = w.target_latitude_rad;
  for (int k = 1; k < o.max_aims && !done(f); ++k) {
    aim_lon -= f.longitude_rad - s.planned_longitude_rad;
    aim_lat -= f.latitude_rad - s.planned_latitude_rad;
    s = solve(w, s, aim_lon, aim_lat, o);
    f = fly_and_keep(s, from_mirror);
  }
  if (fallback) {
    const Flight fb = fly(w, *fallback);
    if (better(fb, best.flight, w)) {
      best.schedule = *fallback;
      best.flight = fb;
      best.fallback = true;
    }
  }
  return best;
}

}  // namespace gnc::oracle
