#include "gnc/entry_ocp/initial_guess.hpp"

#include <cmath>

#include "gnc/entry/parameters.hpp"

namespace gnc::entry_ocp {

namespace {
constexpr double kStep = 0.5;  // [s]

using X = Eigen::Matrix<double, entry::kNumStates, 1>;

X rates(const entry::TimeProblem& pb, const X& x, const Eigen::VectorXd& p) {
  X f;
  const double u = 0.0;
  pb.dynamics(x.data(), &u, p.data(), f.data());
  return f;
}

double great_circle(double lon1, double lat1, double lon2, double lat2, double radius) {
  const double s = std::sin(0.5 * (lat2 - lat1)), t = std::sin(0.5 * (lon2 - lon1));
  const double a = s * s + std::cos(lat1) * std::cos(lat2) * t * t;
  return 2.0 * radius * std::asin(std::sqrt(std::fmin(1.0, a)));
}
}  // namespace

ConstantBankGuess fly_constant_bank(const entry::TimeProblem& pb, const Eigen::VectorXd& p, double bank) {
  X x;
  for (int j = 0; j < 6; ++j) x[j] = p[entry::kHs + j];
  x[entry::kXSigma] = bank;
  const double hf = p[entry::kHf];
  ConstantBankGuess g;
  g.bank_rad = bank;
  for (double t = 0.0; t < kMaxDuration; t += kStep) {
    const X k1 = rates(pb, x, p), k2 = rates(pb, x + 0.5 * kStep * k1, p), k3 = rates(pb, x + 0.5 * kStep * k2, p),
            k4 = rates(pb, x + kStep * k3, p);
    const X xn = x + kStep / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (xn[entry::kXH] <= hf) {
      const double w = (x[entry::kXH] - hf) / (x[entry::kXH] - xn[entry::kXH]);
      const X xf = x + w * (xn - x);
      g.reached = true;
      g.duration_s = t + w * kStep;
      g.final_velocity = xf[entry::kXV];
      g.miss_m = great_circle(xf[entry::kXLon], xf[entry::kXLat], p[entry::kLonf], p[entry::kLatf],
                              pb.model().planet.radius);
      return g;
    }
    if (xn[entry::kXH] > p[entry::kHs] + 1.0 || xn[entry::kXV] < 50.0) return g;  // skip-out or stalled
    x = xn;
  }
  return g;
}

ConstantBankGuess best_constant_bank(const entry::TimeProblem& pb, const Eigen::VectorXd& p) {
  ConstantBankGuess best;
  for (int b = -150; b <= 150; b += 5) {
    const ConstantBankGuess g = fly_constant_bank(pb, p, b * models::kDegToRad);
    if (g.reached && (!best.reached || g.miss_m < best.miss_m)) best = g;
  }
  return best;
}

void set_constant_bank_start(EntryNlp& nlp, const ConstantBankGuess& g) {
  const sensitivity::Layout& L = nlp.layout();
  const Eigen::VectorXd& p = nlp.parameters();
  Eigen::VectorXd x0(entry::kNumStates);
  for (int j = 0; j < 6; ++j) x0[j] = p[entry::kHs + j];
  x0[entry::kXSigma] = g.bank_rad;
  nlp.set_start_from_controls(Eigen::MatrixXd::Zero(L.lu(), 1), x0, g.duration_s);
}

}  // namespace gnc::entry_ocp
