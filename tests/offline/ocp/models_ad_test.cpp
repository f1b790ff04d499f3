// The AD scalars through the libs/flight/models entry dynamics (splines, Eigen vectors, branches):
// first derivatives against Eigen::AutoDiffScalar, second derivatives against central
// differences of the first.
#include <gtest/gtest.h>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/autodiff.hpp"
#include "gnc/models/entry_model.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/ocp/models_scalar.hpp"

namespace gm = gnc::models;
using gnc::ocp::ad::Dual1;
using gnc::ocp::ad::Dual2;

namespace {

auto model() {
  static const gm::AtmosphereTable atm = gm::make_atmosphere(gm::AtmosphereVariant::Nominal);
  static const gm::AeroTable aero = gm::AeroTable::representative();
  return gm::make_entry_model(gm::Planet::guidance(), gm::Vehicle{}, atm, aero);
}

template <class T>
gm::StateVector<T> rates(const Eigen::Matrix<double, 7, 1>& y) {
  gm::StateVector<T> x;
  for (int i = 0; i < 6; ++i) x[i] = T::variable(y[i], i, 7);
  return gm::time_rates(model(), x, T::variable(y[6], 6, 7));
}

}  // namespace

TEST(ModelsAd, EntryDynamicsDerivatives) {
  Eigen::Matrix<double, 7, 1> y;
  y << 40e3, 0.3, -0.2, 3200.0, -0.12, 0.8, 0.6;  // h, lon, lat, v, gamma, chi, bank
  const gm::StateVector<Dual2> f2 = rates<Dual2>(y);
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  gm::StateVector<AD> xa;
  for (int i = 0; i < 6; ++i) xa[i] = AD(y[i], 7, i);
  const gm::StateVector<AD> fa = gm::time_rates(model(), xa, AD(y[6], 7, 6));
  const double steps[7] = {0.1, 1e-6, 1e-6, 1e-3, 1e-6, 1e-6, 1e-6};
  for (int r = 0; r < 6; ++r) {
    EXPECT_NEAR(f2[r].v, fa[r].value(), 1e-12 * (1 + std::fabs(fa[r].value())));
    EXPECT_LT((f2[r].g - fa[r].derivatives()).norm(), 1e-12 * (1 + fa[r].derivatives().norm()));
    for (int c = 0; c < 7; ++c) {
      Eigen::Matrix<double, 7, 1> yp = y, ym = y;
      yp[c] += steps[c];
      ym[c] -= steps[c];
      const Eigen::VectorXd col = (rates<Dual1>(yp)[r].g - rates<Dual1>(ym)[r].g) / (2 * steps[c]);
      // Difference noise is about 1e-16 |g| / step.
      const double noise = 1e-8 * f2[r].g.norm() / (steps[c] * 1e6);
      EXPECT_LT((col - f2[r].H.col(c)).norm(), 1e-5 * f2[r].H.col(c).norm() + noise) << "row " << r << " col " << c;
    }
  }
}
