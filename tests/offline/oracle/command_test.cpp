// The oracle's bank commands: the profile's exact integrals against the closed forms, and the
// attitude loop (guidance::attitude_rates, integrated finely with the command held over each 0.1 s
// step as the simulation holds it) flying the command schedule along the planned profile, which
// the plain profile as a command does not; a profile through 180 deg is flown through it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "gnc/models/constants.hpp"
#include "gnc/oracle/command.hpp"
#include "gnc/scenario/derived.hpp"
#include "gnc/guidance/attitude_loop.hpp"

namespace {

using gnc::oracle::BankProfile;
constexpr double kDeg = gnc::models::kDegToRad;
constexpr double kStep = 0.1;

// A profile of piecewise-linear acceleration sampled from a(t) on knots every 2 s.
BankProfile sampled(const std::function<double(double)>& a, double end, double sigma0) {
  std::vector<double> t, v;
  for (double s = 0.0; s <= end + 1e-9; s += 2.0) t.push_back(s), v.push_back(a(s));
  return BankProfile(t, v, sigma0, 0.0);
}

// The loop flown from rest at sigma0 with each tick's command held, RK4 at 1 ms; returns the
// largest |bank - profile| over the ticks (and the smallest |bank| when min_abs is given).
double loop_error(const gnc::guidance::AttitudeLoopConfig& c, const std::vector<gnc::scenario::BankPoint>& schedule,
                  const BankProfile& p, double* min_abs = nullptr) {
  gnc::scenario::OpenLoop o;
  o.schedule = schedule;
  double x[3] = {p.at(0.0).sigma, 0.0, 0.0}, worst = 0.0;
  if (min_abs) *min_abs = 1e9;
  for (size_t k = 0; k + 1 < schedule.size(); ++k) {
    const double t = static_cast<double>(k) * kStep;
    const double cmd = gnc::scenario::open_loop_bank_deg(o, t) * kDeg;
    auto f = [&](const double* s, double* d) {
      const gnc::guidance::AttitudeRates r = gnc::guidance::attitude_rates(c, cmd, s[0], s[1], s[2]);
      d[0] = r.bank_rate, d[1] = r.bank_accel, d[2] = r.error;
    };
    const int n = 100;
    const double h = kStep / n;
    for (int i = 0; i < n; ++i) {
      double k1[3], k2[3], k3[3], k4[3], y[3];
      f(x, k1);
      for (int j = 0; j < 3; ++j) y[j] = x[j] + 0.5 * h * k1[j];
      f(y, k2);
      for (int j = 0; j < 3; ++j) y[j] = x[j] + 0.5 * h * k2[j];
      f(y, k3);
      for (int j = 0; j < 3; ++j) y[j] = x[j] + h * k3[j];
      f(y, k4);
      for (int j = 0; j < 3; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    const double diff = std::remainder(x[0] - p.at(t + kStep).sigma, 2.0 * gnc::models::kPi);
    worst = std::max(worst, std::fabs(diff));
    if (min_abs) *min_abs = std::min(*min_abs, std::fabs(std::remainder(x[0], 2.0 * gnc::models::kPi)));
  }
  return worst;
}

}  // namespace

TEST(OracleCommand, ProfileIntegratesItsAccelerationExactly) {
  // Linear acceleration a(t) = a0 + b t on one interval: rate a0 t + b t^2/2, angle a0 t^2/2 + b t^3/6.
  const double a0 = 0.01, b = -0.002, s0 = 0.3, r0 = 0.05;
  const BankProfile p({0.0, 4.0, 10.0}, {a0, a0 + 4.0 * b, a0 + 10.0 * b}, s0, r0);
  for (double t : {0.0, 1.5, 4.0, 7.25, 10.0}) {
    const BankProfile::Value v = p.at(t);
    EXPECT_NEAR(v.accel, a0 + b * t, 1e-15) << t;
    EXPECT_NEAR(v.rate, r0 + a0 * t + b * t * t / 2.0, 1e-14) << t;
    EXPECT_NEAR(v.sigma, s0 + r0 * t + a0 * t * t / 2.0 + b * t * t * t / 6.0, 1e-14) << t;
  }
  EXPECT_EQ(p.at(12.0).sigma, p.at(10.0).sigma);  // held beyond the end
  EXPECT_EQ(p.at(12.0).rate, 0.0);
}

TEST(OracleCommand, TheLoopFliesTheScheduleAlongTheProfile) {
  const gnc::guidance::AttitudeLoopConfig c;  // the simulation's defaults: 15 deg/s, 5 deg/s^2
  // A reversal-like profile within the oracle's limits (7.5 deg/s, 3 deg/s^2): up to 6.4 deg/s.
  const auto accel = [](double t) { return 0.5 * kDeg * std::sin(2.0 * gnc::models::kPi * t / 40.0); };
  const BankProfile p = sampled(accel, 80.0, 60.0 * kDeg);
  const auto schedule = gnc::oracle::command_schedule(p, c, kStep, 80.0);
  ASSERT_EQ(schedule.size(), 801u);
  EXPECT_EQ(schedule[10].time_s, 10 * kStep);  // exactly the tick time, as the simulation computes it
  const double err = loop_error(c, schedule, p);
  EXPECT_LT(err, 0.05 * kDeg) << err / kDeg;
  // The profile itself as the command lags by about rate / kp: degrees, not hundredths.
  std::vector<gnc::scenario::BankPoint> plain;
  for (const auto& s : schedule) plain.push_back({s.time_s, p.at(s.time_s).sigma / kDeg});
  EXPECT_GT(loop_error(c, plain, p), 2.0 * kDeg);
}

TEST(OracleCommand, AProfileThroughLiftDownIsFlownThroughIt) {
  const gnc::guidance::AttitudeLoopConfig c;
  // From 150 deg up through 180 deg to 214 deg (= -146 deg) at up to 6.4 deg/s.
  const auto accel = [](double t) { return t < 20.0 ? 1.0 * kDeg * std::sin(2.0 * gnc::models::kPi * t / 20.0) : 0.0; };
  const BankProfile p = sampled(accel, 40.0, 150.0 * kDeg);
  ASSERT_GT(p.at(40.0).sigma / kDeg, 200.0);
  const auto schedule = gnc::oracle::command_schedule(p, c, kStep, 40.0);
  for (const auto& s : schedule) ASSERT_LE(std::fabs(s.bank_deg), 180.0);  // valid scenario values
  double min_abs = 0.0;
  EXPECT_LT(loop_error(c, schedule, p, &min_abs), 0.05 * kDeg);
  EXPECT_GT(min_abs, 140.0 * kDeg);  // never rolled towards lift-up (it ends at -146 deg)
}
