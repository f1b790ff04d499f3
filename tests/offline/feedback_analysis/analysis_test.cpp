// Boundary search (Appendix H, Algorithm 4), the correction space of the rocket car, and the
// Theta benchmark report.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "gnc/feedback_analysis/boundary_search.hpp"
#include "gnc/feedback_analysis/correction_space.hpp"
#include "gnc/feedback_analysis/problem_registry.hpp"
#include "gnc/feedback_analysis/theta_benchmark.hpp"
#include "../../flight/feedback_law/rocket_car_fixture.hpp"

using namespace gnc::feedback_analysis;

TEST(BoundarySearch, FindsAKnownThresholdToTheRequestedAccuracy) {
  for (double threshold : {0.37, 3.0, 1234.5}) {
    BoundaryOptions o;
    o.accuracy = 0.01;
    const Boundary b = find_boundary([&](double a) { return a <= threshold; }, o);
    EXPECT_LE(b.alpha, threshold);
    EXPECT_GT(b.fail, threshold);
    EXPECT_LE((b.fail - b.alpha) / b.alpha, 0.01);
  }
}

TEST(BoundarySearch, TerminatesWhenNothingOrEverythingIsAdmissible) {
  BoundaryOptions o;
  o.max_alpha = 1e6;
  Boundary b = find_boundary([](double) { return false; }, o);
  EXPECT_EQ(b.alpha, 0.0);
  EXPECT_LE(b.evaluations, o.max_evaluations);
  b = find_boundary([](double) { return true; }, o);
  EXPECT_EQ(b.fail, 0.0);
  EXPECT_GE(b.alpha, 1e6);
}

TEST(CorrectionSpace, RocketCarBoundariesSeparateValidFromInvalidUpdates) {
  const auto& c = gnc::feedback_law::test::rocket_car();
  const auto g = constraints_for(c);
  CorrectionSpaceOptions o;
  o.every = 5;  // references 0 and 5
  o.boundary.max_alpha = 50.0;
  // The fixed-matrix iteration (5.17): its valid set is an interval on each ray here, so 10 %
  // beyond the bisected boundary is invalid. With the Broyden corrector the valid set along a ray
  // can have gaps (t_d: valid again at 1.1 times the first boundary), which the bisection of
  // Algorithm 4 does not see (docs/feedback_law.md).
  o.theta.realtime.broyden = false;
  const CorrectionSpace s = correction_space(c, *g, o);
  ASSERT_EQ(static_cast<int>(s.points.size()), 2 * c.np);
  EXPECT_EQ(s.names[gnc::rocket_car::kRs], "r_s");
  gnc::feedback_law::Theta theta(c, *g, o.theta);
  for (const CorrectionPoint& p : s.points) {
    EXPECT_LE(p.theta_min, 0.0);
    EXPECT_GE(p.theta_max, 0.0);
    EXPECT_GT(p.theta_max - p.theta_min, 0.0) << s.names[p.direction];  // Theta corrects something in every direction
    EXPECT_TRUE(std::isnan(p.feasible_max));
    for (double alpha : {p.theta_min, p.theta_max}) {  // the boundary is admissible ...
      Eigen::VectorXd q = c.references[p.reference].data.p0;
      q[p.direction] += alpha;
      EXPECT_TRUE(theta.update(q).valid) << s.names[p.direction] << " " << alpha;
    }
    if (p.theta_max < 0.9 * o.boundary.max_alpha) {  // ... and 10 % beyond it is not (5 % accuracy)
      Eigen::VectorXd q = c.references[p.reference].data.p0;
      q[p.direction] += 1.1 * p.theta_max;
      EXPECT_FALSE(theta.update(q).valid) << s.names[p.direction] << " " << p.theta_max;
    }
  }
  const std::string csv = to_csv(s);
  EXPECT_EQ(csv.rfind("reference,tau,time_s,direction,parameter,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * c.np);
}

TEST(CorrectionSpace, ResolveAddsTheNlpBoundary) {
  const auto& c = gnc::feedback_law::test::rocket_car();
  const auto g = constraints_for(c);
  CorrectionSpaceOptions o;
  o.every = c.lp();  // reference 0 only
  o.resolve = true;
  o.boundary.max_alpha = 0.05;  // the NLP is solvable throughout: the search ends at max_alpha
  const CorrectionSpace s = correction_space(c, *g, o);
  for (const CorrectionPoint& p : s.points) {
    EXPECT_GE(p.feasible_max, 0.05) << s.names[p.direction];
    EXPECT_LE(p.feasible_min, -0.05) << s.names[p.direction];
  }
}

TEST(ThetaBenchmark, ReportsTheRequestedFigures) {
  const auto& c = gnc::feedback_law::test::rocket_car();
  const auto g = constraints_for(c);
  ThetaBenchmarkOptions o;
  o.samples = 20;
  const ThetaBenchmark b = benchmark_theta(c, *g, 12345, o);
  EXPECT_EQ(b.samples, 20);
  EXPECT_EQ(b.full_iteration_samples, 20);
  EXPECT_GT(b.update_median_ms, 0.0);
  EXPECT_GE(b.update_p99_ms, b.update_median_ms);
  const nlohmann::json j = nlohmann::json::parse(to_json(b));
  EXPECT_EQ(j["catalog_bytes"], 12345);
  for (const char* k : {"nearest_search", "interpolation", "p_step", "q_step", "constraints"})
    EXPECT_TRUE(j["breakdown_ms"].contains(k)) << k;
  EXPECT_TRUE(j.contains("update_median_ms"));
  EXPECT_TRUE(j.contains("update_p99_ms"));
  // As flown the corrector stops when converged: never more work than the fixed-work update.
  EXPECT_LE(b.flown_iterations_max, 15);
  EXPECT_LE(b.flown_iterations_median, b.flown_iterations_max);
  EXPECT_GT(b.flown_valid, 0);
  EXPECT_LE(b.flown_valid, b.samples);
  EXPECT_LE(b.flown_median_ms, b.flown_max_ms);
  EXPECT_EQ(j["flown"]["converged"], b.flown_valid);
  EXPECT_EQ(j["flown"]["iterations_max"], b.flown_iterations_max);
}
