#include "gnc/oracle/command.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/constants.hpp"

namespace gnc::oracle {

namespace {
// atanh of a demand kept inside the tanh's range (a profile beyond the loop's limits is flown as
// closely as the loop allows).
double inverse_tanh(double x) { return std::atanh(std::clamp(x, -0.99, 0.99)); }
}  // namespace

BankProfile::BankProfile(std::vector<double> t, std::vector<double> a, double sigma0, double rate0)
    : t_(std::move(t)), a_(std::move(a)) {
  if (t_.size() < 2 || t_.size() != a_.size()) throw std::invalid_argument("BankProfile: needs matching knots, >= 2");
  sigma_.assign(t_.size(), sigma0);
  rate_.assign(t_.size(), rate0);
  for (size_t i = 0; i + 1 < t_.size(); ++i) {
    const double h = t_[i + 1] - t_[i];
    if (!(h > 0.0)) throw std::invalid_argument("BankProfile: knots must increase");
    const double da = a_[i + 1] - a_[i];
    rate_[i + 1] = rate_[i] + a_[i] * h + da * h / 2.0;
    sigma_[i + 1] = sigma_[i] + rate_[i] * h + a_[i] * h * h / 2.0 + da * h * h / 6.0;
  }
}

BankProfile::Value BankProfile::at(double t) const {
  if (t > t_.back()) return {sigma_.back(), 0.0, 0.0};
  if (t == t_.back()) return {sigma_.back(), rate_.back(), a_.back()};
  if (t <= t_.front()) return {sigma_.front(), rate_.front(), a_.front()};
  const size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i], s = t - t_[i], da = (a_[i + 1] - a_[i]) / h;
  return {sigma_[i] + rate_[i] * s + a_[i] * s * s / 2.0 + da * s * s * s / 6.0,
          rate_[i] + a_[i] * s + da * s * s / 2.0, a_[i] + da * s};
}

std::vector<scenario::BankPoint> command_schedule(const BankProfile& p, const guidance::AttitudeLoopConfig& c,
                                                  double step_s, double end_s) {
  std::vector<scenario::BankPoint> out;
  double integral = 0.0;  // of the angle error, as the loop integrates it
  for (uint64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * step_s;  // as sim::EnvironmentSimulation::time_s
    if (t > end_s) break;
    const BankProfile::Value v = p.at(t + 0.5 * step_s);
    const double rate_demand = v.rate + (c.kd > 0.0 ? c.max_accel / c.kd * inverse_tanh(v.accel / c.max_accel) : 0.0);
    const double lead = c.kp > 0.0 ? (c.max_rate * inverse_tanh(rate_demand / c.max_rate) - c.ki * integral) / c.kp : 0.0;
    integral += lead * step_s;
    out.push_back({t, std::clamp(guidance::wrap_angle(v.sigma + lead) / models::kDegToRad, -180.0, 180.0)});
  }
  return out;
}

}  // namespace gnc::oracle
