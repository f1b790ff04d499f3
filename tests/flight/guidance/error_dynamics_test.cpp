// The tracker's closed loop on the exact guidance model, in the energy domain: the vehicle flies
// the energy-domain equations of motion (2.23-2.25) of the same model the law evaluates
// (altitude window 0, sensed drag = model drag, no bank limits: the pre-saturation command
// u = l + o with s = 1 is flown, and a lift factor of 100 keeps the bank magnitude and so the
// integral unsaturated), so the feedback linearisation is exact. The tracked error
// must then follow the designed linear dynamics (3.36) with the integral,
//   characteristic polynomial (mu + p)(mu^2 + 2 zeta omega mu + omega^2) in s = E_0 - E,
// on ln D - ln D_ref (relative form, the default) and on D - D_ref (absolute form, (3.33) as
// printed). The reference is a spline without states (its derivatives are the spline's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Core>

#include "closed_loop.hpp"
#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/models/eom_energy.hpp"
#include "gnc/models/rk4.hpp"

namespace gnc::guidance::testing {
namespace {

using models::StateVector;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

double energy_of(const GuidanceModel& m, const StateVector<double>& x) {
  return 0.5 * x[models::kV] * x[models::kV] - m.planet.mu / (m.planet.radius + x[models::kH]);  // (2.20)
}

double drag_of(const GuidanceModel& m, const StateVector<double>& x) {
  return model_point(m, x[models::kH], x[models::kV]).drag;
}

// One energy step dE (< 0) at constant vertical lift-over-drag u, RK4 in two sub-steps.
StateVector<double> step(const GuidanceModel& m, double u, const StateVector<double>& x, double dE) {
  const auto f = [&](double, const StateVector<double>& s) {
    const double d = drag_of(m, s);
    return models::energy_rates_from_aero(m.planet, s, d, u * d, 0.0);
  };
  return models::rk4_integrate(f, 0.0, x, dE / 2, 2);
}

StateVector<double> entry_state(double altitude_m) {
  StateVector<double> x;
  x << altitude_m, 0.0, 0.0, 5300.0, -10.0 * kDeg, 90.0 * kDeg;
  return x;
}

constexpr double kStepE = -500.0;   // J/kg per tracker call (about 10 Hz at D = 10 m/s^2)
constexpr double kSpanE = 2.0e6;    // flight energy of the comparison (4 / omega)
constexpr double kRefLod = 0.05;    // reference vertical L/D

// Reference: flown at u = kRefLod from the nominal start, sampled every 20 steps.
msg::ReferenceTrajectory reference(const GuidanceModel& m) {
  msg::ReferenceTrajectory r;
  r.valid = true;
  r.seq = 1;
  StateVector<double> x = entry_state(53e3);
  for (int i = 0; i * -kStepE <= kSpanE + 40 * -kStepE; ++i) {
    if (i % 20 == 0) {
      r.energy_jkg.push_back(energy_of(m, x));
      r.drag_mps2.push_back(drag_of(m, x));
      r.lod_vertical.push_back(kRefLod);
    }
    x = step(m, kRefLod, x, kStepE);
  }
  return r;
}

// Designed error dynamics in s: (w, e, e_s), w = integral of e ds.
using Linear = Eigen::Vector3d;
Linear linear_step(const TrackingGains& g, const Linear& y, double ds) {
  // e_EE = -K_P e - K_D e_E - K_I J with e_E = -e_s, J = -w (dE = -ds).
  const auto f = [&](double, const Linear& z) {
    Linear d;
    d << z[1], z[2], -g.kp * z[1] + g.kd * z[2] + g.ki * z[0];
    return d;
  };
  return models::rk4_integrate(f, 0.0, y, ds / 4, 4);
}

struct Comparison {
  double e0 = 0.0, worst = 0.0, final_flown = 0.0, final_linear = 0.0;
};

// Flies the tracker from a start 800 m below the reference's start (about 700 m below the
// reference at the same energy) and compares its error with the designed linear response from
// the same initial error and error rate.
Comparison fly(bool relative) {
  const GuidanceModel m = guidance_model();
  DragTrackerConfig c;
  c.relative_error = relative;
  c.altitude_window_m = 0.0;
  c.feedback_limit = 1e6;
  c.max_time_frequency_rad_s = 1e3;  // constant gains in energy
  c.blend.full_fraction = 1e-6;  // s = 1 everywhere: the full linearisation
  c.engage_drag_mps2 = 0.1;
  DragTracker tr(c, m);
  EXPECT_EQ(tr.set_reference(reference(m)), ReferenceError::None);
  StateVector<double> x = entry_state(52.2e3);
  Comparison out;
  Linear y = Linear::Zero();
  for (int i = 0; i * -kStepE <= kSpanE; ++i) {
    msg::NavEstimate nav;
    nav.altitude_m = x[models::kH];
    nav.velocity_mps = x[models::kV];
    nav.flight_path_rad = x[models::kGamma];
    nav.heading_rad = x[models::kChi];
    nav.energy_jkg = energy_of(m, x);
    nav.drag_mps2 = drag_of(m, x);
    nav.lift_factor = 100.0;  // (L/D)_m 100 times the capsule's: the bank never saturates
    tr.step(nav);
    const TrackingTerms& t = tr.last();
    EXPECT_TRUE(t.engaged);
    EXPECT_FALSE(t.feedback_limited);
    EXPECT_EQ(t.bank.saturation, 0);  // the integral is never frozen
    if (i == 0) {
      y << 0.0, t.error, -t.error_d1;
      out.e0 = t.error;
    }
    out.worst = std::fmax(out.worst, std::fabs(t.error - y[1]));
    out.final_flown = t.error;
    out.final_linear = y[1];
    x = step(m, t.lod_cmd, x, kStepE);
    y = linear_step(tr.gains(), y, -kStepE);
  }
  std::printf("%s: e0 %.4g, final %.4g (designed %.4g), worst deviation %.3g of e0\n",
              relative ? "relative" : "absolute", out.e0, out.final_flown, out.final_linear,
              out.worst / std::fabs(out.e0));
  return out;
}

TEST(ErrorDynamics, RelativeErrorFollowsTheDesignedPolynomial) {
  const Comparison r = fly(true);
  EXPECT_GT(r.e0, 0.02);  // lower than the reference: more drag
  EXPECT_LT(r.worst, 2e-3 * std::fabs(r.e0));
  EXPECT_LT(std::fabs(r.final_flown), 0.3 * std::fabs(r.e0));  // it did decay (4 / omega of flight)
}

TEST(ErrorDynamics, AbsoluteErrorFollowsTheDesignedPolynomial) {
  const Comparison r = fly(false);
  EXPECT_GT(r.e0, 0.02);  // [m/s^2]
  EXPECT_LT(r.worst, 2e-3 * std::fabs(r.e0));
  EXPECT_LT(std::fabs(r.final_flown), 0.3 * std::fabs(r.e0));
}

}  // namespace
}  // namespace gnc::guidance::testing
