#include "gnc/random/random_source.hpp"

#include <gtest/gtest.h>

#include <cmath>

using gnc::random::RandomSource;

TEST(RandomSource, SameSeedSameSequence) {
  RandomSource a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.normal(), b.normal());
}

TEST(RandomSource, UniformMomentsAndRange) {
  RandomSource r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.003);               // 1/2
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12.0, 0.002);  // variance 1/12
}

TEST(RandomSource, NormalMoments) {
  RandomSource r(11);
  const int n = 200000;
  double s1 = 0, s2 = 0, s4 = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    if (std::fabs(x) > 2.0) ++beyond2;
  }
  EXPECT_NEAR(s1 / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
  EXPECT_NEAR(s4 / n, 3.0, 0.05);                        // kurtosis of a normal
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 0.0455, 0.002);  // P(|x| > 2)
}

TEST(RandomSource, DerivedStreamsDiffer) {
  EXPECT_NE(gnc::random::derive_seed(1, 0), gnc::random::derive_seed(1, 1));
  EXPECT_NE(gnc::random::derive_seed(1, 0), gnc::random::derive_seed(2, 0));
  EXPECT_EQ(gnc::random::derive_seed(5, 3), gnc::random::derive_seed(5, 3));
}
