// Nearest reference search (5.59, 5.79) against brute force, and the (5.61) weights.
#include <gtest/gtest.h>

#include "gnc/feedback_law/nearest_reference.hpp"
#include "gnc/feedback_law/norm_weights.hpp"
#include "rocket_car_fixture.hpp"

using namespace gnc::feedback_law;

TEST(NearestReference, WeightedDistanceIsTheQuadraticForm) {
  const std::vector<double> w = {2.0, 0.5};
  const double p[2] = {1.0, 3.0}, q[2] = {0.0, 1.0};
  EXPECT_DOUBLE_EQ(weighted_distance2(w, p, q, 2), 2.0 * 1.0 + 0.5 * 4.0);  // (5.59)
}

TEST(NearestReference, MeanOfTraceNormalisedDiagonals) {
  Eigen::VectorXd a(2), b(2);
  a << 1.0, 3.0;  // trace 4
  b << 2.0, 0.0;  // trace 2
  const std::vector<double> w = mean_normalised_weights({a, b});  // (5.61)
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w[0], 0.5 * (0.25 + 1.0));
  EXPECT_DOUBLE_EQ(w[1], 0.5 * (0.75 + 0.0));
  EXPECT_TRUE(mean_normalised_weights({a, Eigen::VectorXd::Zero(2)}).empty());
}

TEST(NearestReference, FindsTheBruteForceNearestPointNearTheTrajectory) {
  const Catalog& c = test::rocket_car();
  const NearestSearch search(c);
  std::mt19937_64 rng(42);
  const int nd = static_cast<int>(c.dense_tau.size());
  int interpolated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int k0 = static_cast<int>(rng() % nd);
    Eigen::VectorXd p = c.dense_p.col(k0);
    for (int j = 0; j < c.np; ++j) p[j] += 0.004 * test::uniform_pm1(rng);
    const NearestReference n = search.find(p.data());
    int best_ref = 0, best_dense = 0;
    for (int i = 1; i < c.lp(); ++i)
      if (weighted_distance2(c.weights, p.data(), c.references[i].data.p0.data(), c.np) <
          weighted_distance2(c.weights, p.data(), c.references[best_ref].data.p0.data(), c.np))
        best_ref = i;
    for (int k = 1; k < nd; ++k)
      if (weighted_distance2(c.weights, p.data(), c.dense_p.col(k).data(), c.np) <
          weighted_distance2(c.weights, p.data(), c.dense_p.col(best_dense).data(), c.np))
        best_dense = k;
    ASSERT_EQ(n.nominal, best_ref) << trial;
    ASSERT_EQ(n.dense, best_dense) << trial;
    EXPECT_EQ(n.tau, c.dense_tau[best_dense]);
    EXPECT_DOUBLE_EQ(n.distance2, weighted_distance2(c.weights, p.data(), c.dense_p.col(best_dense).data(), c.np));
    // tau(r) lies in [tau(lower), tau(upper)] with the interpolation weight s
    EXPECT_LE(c.references[n.lower].tau, n.tau);
    if (n.upper != n.lower) {
      ++interpolated;
      EXPECT_EQ(n.upper, n.lower + 1);
      EXPECT_NEAR(c.references[n.lower].tau + n.s * (c.references[n.upper].tau - c.references[n.lower].tau), n.tau, 1e-15);
      EXPECT_GT(n.s, 0.0);
      EXPECT_LT(n.s, 1.0);
    } else {
      EXPECT_EQ(n.s, 0.0);
    }
  }
  EXPECT_GT(interpolated, 100);  // most of T_dense lies between references
}

TEST(NearestReference, AReferenceParameterFindsItself) {
  const Catalog& c = test::rocket_car();
  const NearestSearch search(c);
  for (int i = 0; i < c.lp(); ++i) {
    const NearestReference n = search.find(c.references[i].data.p0.data());
    EXPECT_EQ(n.nominal, i);
    EXPECT_EQ(n.lower, i);
    EXPECT_EQ(n.upper, i);
    EXPECT_EQ(n.distance2, 0.0);
  }
}
