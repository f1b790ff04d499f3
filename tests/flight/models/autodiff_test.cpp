// AD: Jacobians of the EOM with Eigen::AutoDiffScalar against central finite differences.
#include <gtest/gtest.h>

#include <random>

#include "gnc/models/autodiff.hpp"
#include "gnc/models/eom_energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;
using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

namespace {
// Columns 0-5: d/dx, column 6: d/dsigma. F(x, sigma) -> 6-vector, templated.
template <class F>
void check_jacobian(const F& f, const gm::StateVector<double>& x, double sigma, double tol) {
  gm::StateVector<AD> xa;
  for (int i = 0; i < 6; ++i) xa[i] = AD(x[i], 7, i);
  const AD sa(sigma, 7, 6);
  const gm::StateVector<AD> ya = f(xa, sa);
  const double steps[7] = {1.0, 1e-6, 1e-6, 1e-3, 1e-6, 1e-6, 1e-6};
  Eigen::Matrix<double, 6, 7> fd, ad;
  for (int j = 0; j < 7; ++j) {
    gm::StateVector<double> xp = x, xm = x;
    double sp = sigma, sm = sigma;
    if (j < 6) {
      xp[j] += steps[j];
      xm[j] -= steps[j];
    } else {
      sp += steps[j];
      sm -= steps[j];
    }
    fd.col(j) = (f(xp, sp) - f(xm, sm)) / (2.0 * steps[j]);
    for (int i = 0; i < 6; ++i) ad(i, j) = ya[i].derivatives()[j];
  }
  const gm::StateVector<double> y = f(x, sigma);
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(ya[i].value(), y[i]);
    // Entries far below the largest of their row (after scaling by the step) are compared
    // against that row scale, the rest relative to themselves.
    double row = 0.0;
    for (int j = 0; j < 7; ++j) row = std::max(row, std::abs(fd(i, j)) * steps[j]);
    for (int j = 0; j < 7; ++j)
      EXPECT_NEAR(ad(i, j), fd(i, j), tol * std::max(std::abs(fd(i, j)), 1e-3 * row / steps[j]))
          << "d f" << i << " / d" << j;
  }
}
}  // namespace

TEST(AutoDiff, TimeDomainJacobianMatchesFiniteDifferences) {
  const auto m = gm::test::perturbed_model(gm::Planet::simulation());
  std::mt19937_64 rng(5);
  for (int k = 0; k < 10; ++k) {
    const gm::StateVector<double> x = gm::test::random_state(rng);
    const double sigma = gm::test::uniform(rng, -3.0, 3.0);
    const auto f = [&](const auto& xs, const auto& s) {
      using S = std::decay_t<decltype(s)>;
      gm::Vector3<S> wind;
      wind << S(20.0), S(-35.0), S(3.0);
      return gm::time_rates(m, xs, s, wind);
    };
    check_jacobian(f, x, sigma, 1e-5);
  }
}

TEST(AutoDiff, EnergyDomainJacobianMatchesFiniteDifferences) {
  const auto m = gm::test::nominal_model(gm::Planet::guidance());
  std::mt19937_64 rng(6);
  for (int k = 0; k < 10; ++k) {
    const gm::StateVector<double> x = gm::test::random_state(rng);
    const double sigma = gm::test::uniform(rng, -3.0, 3.0);
    const auto f = [&](const auto& xs, const auto& s) { return gm::energy_rates(m, xs, s); };
    check_jacobian(f, x, sigma, 1e-5);
  }
}
