// ADOL-C (taped adouble) through the templated EOM: the Jacobian equals the Eigen AutoDiff one.
// The NumTraits and ValueOf glue below is what an ADOL-C user of gnc_models needs.
#include <adolc/adolc.h>

#include <Eigen/Core>

namespace Eigen {
template <>
struct NumTraits<adouble> : NumTraits<double> {
  typedef adouble Real;
  typedef adouble NonInteger;
  typedef adouble Nested;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 3, MulCost = 3 };
};
}  // namespace Eigen

#include "gnc/models/scalar.hpp"

template <>
struct gnc::models::ValueOf<adouble> {
  static double get(const adouble& x) { return x.getValue(); }
};

#include <gtest/gtest.h>

#include <random>

#include "gnc/models/autodiff.hpp"
#include "gnc/models/eom_time.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;

TEST(Adolc, TimeDomainJacobianEqualsEigenAutoDiff) {
  const auto m = gm::test::perturbed_model(gm::Planet::simulation());
  std::mt19937_64 rng(9);
  const gm::StateVector<double> x = gm::test::random_state(rng);
  const double sigma = 0.7;
  gm::Vector3<double> wind(12.0, -7.0, 1.0);
  // ADOL-C tape of (x, sigma) -> x-dot.
  double y[6];
  trace_on(11);
  gm::StateVector<adouble> xa;
  for (int i = 0; i < 6; ++i) xa[i] <<= x[i];
  adouble sa;
  sa <<= sigma;
  gm::Vector3<adouble> wa;
  for (int i = 0; i < 3; ++i) wa[i] = wind[i];
  gm::StateVector<adouble> da = gm::time_rates(m, xa, sa, wa);
  for (int i = 0; i < 6; ++i) da[i] >>= y[i];
  trace_off();
  double in[7];
  for (int i = 0; i < 6; ++i) in[i] = x[i];
  in[6] = sigma;
  double** J = myalloc2(6, 7);
  ASSERT_GE(jacobian(11, 6, 7, in, J), 0);
  // Eigen AutoDiff reference.
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  gm::StateVector<AD> xe;
  for (int i = 0; i < 6; ++i) xe[i] = AD(x[i], 7, i);
  gm::Vector3<AD> we;
  for (int i = 0; i < 3; ++i) we[i] = AD(wind[i]);
  const gm::StateVector<AD> de = gm::time_rates(m, xe, AD(sigma, 7, 6), we);
  const gm::StateVector<double> d = gm::time_rates(m, x, sigma, wind);
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(y[i], d[i]);
    for (int j = 0; j < 7; ++j)
      EXPECT_NEAR(J[i][j], de[i].derivatives()[j], 1e-12 * (1.0 + std::abs(de[i].derivatives()[j]))) << i << "," << j;
  }
  myfree2(J);
}
