// Reference interpolation against an analytic drag-energy profile.
#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"
#include "gnc/guidance/reference_profile.hpp"

namespace gnc::guidance {
namespace {

// D(E) = 40 exp(-((E - 6e6)/3e6)^2) + 2, u(E) = 0.1 + 0.05 sin(E / 2e6).
double drag(double e) { const double x = (e - 6e6) / 3e6; return 40.0 * std::exp(-x * x) + 2.0; }
double drag_d1(double e) { const double x = (e - 6e6) / 3e6; return 40.0 * std::exp(-x * x) * (-2.0 * x) / 3e6; }
double drag_d2(double e) {
  const double x = (e - 6e6) / 3e6;
  return 40.0 * std::exp(-x * x) * (4.0 * x * x - 2.0) / (3e6 * 3e6);
}
double lod(double e) { return 0.1 + 0.05 * std::sin(e / 2e6); }

msg::ReferenceTrajectory analytic_reference(int n) {
  msg::ReferenceTrajectory r;
  r.valid = true;
  r.seq = 7;
  for (int i = 0; i < n; ++i) {  // decreasing energy, 1.4e7 .. 1e5
    const double e = 1.4e7 - (1.4e7 - 1e5) * i / (n - 1);
    r.energy_jkg.push_back(e);
    r.drag_mps2.push_back(drag(e));
    r.lod_vertical.push_back(lod(e));
  }
  return r;
}

TEST(ReferenceProfile, MatchesAnalyticProfileAndDerivatives) {
  const ReferenceProfile p(analytic_reference(161));
  double max_d0 = 0, max_d1 = 0, max_d2 = 0, max_u = 0;
  for (int k = 0; k <= 1000; ++k) {  // interior, away from the natural end conditions
    const double e = 1.0e6 + (1.3e7 - 1.0e6) * k / 1000.0;
    const ReferencePoint r = p.at(e);
    max_d0 = std::fmax(max_d0, std::fabs(r.drag_mps2 - drag(e)));
    max_d1 = std::fmax(max_d1, std::fabs(r.drag_d1 - drag_d1(e)));
    max_d2 = std::fmax(max_d2, std::fabs(r.drag_d2 - drag_d2(e)));
    max_u = std::fmax(max_u, std::fabs(r.lod_vertical - lod(e)));
  }
  // Peak values: D 42, |D'| 1.6e-5, |D''| 8.9e-12.
  EXPECT_LT(max_d0, 1e-4);
  EXPECT_LT(max_d1, 1e-9);
  EXPECT_LT(max_d2, 5e-14);
  EXPECT_LT(max_u, 1e-6);
}

TEST(ReferenceProfile, ConvergesWithFourthOrderInValue) {
  auto err = [](int n) {
    const ReferenceProfile p(analytic_reference(n));
    double m = 0;
    for (int k = 0; k <= 999; ++k) {
      const double e = 2e6 + 1e7 * (k + 0.37) / 1000.0;
      m = std::fmax(m, std::fabs(p.at(e).drag_mps2 - drag(e)));
    }
    return m;
  };
  const double ratio = err(41) / err(81);
  EXPECT_GT(ratio, 12.0);  // ~16 for a fourth-order interpolant
}

TEST(ReferenceProfile, HoldsValuesOutsideTheRange) {
  const msg::ReferenceTrajectory r = analytic_reference(50);
  const ReferenceProfile p(r);
  const ReferencePoint hi = p.at(2e7);
  EXPECT_DOUBLE_EQ(hi.drag_mps2, r.drag_mps2.front());
  EXPECT_DOUBLE_EQ(hi.lod_vertical, r.lod_vertical.front());
  EXPECT_EQ(hi.drag_d1, 0.0);
  EXPECT_EQ(hi.drag_d2, 0.0);
  const ReferencePoint lo = p.at(-1e5);
  EXPECT_DOUBLE_EQ(lo.drag_mps2, r.drag_mps2.back());
  EXPECT_EQ(lo.drag_d1, 0.0);
  EXPECT_DOUBLE_EQ(p.energy_max(), r.energy_jkg.front());
  EXPECT_DOUBLE_EQ(p.energy_min(), r.energy_jkg.back());
}

TEST(ReferenceProfile, PassesThroughTheSamples) {
  const msg::ReferenceTrajectory r = analytic_reference(20);
  const ReferenceProfile p(r);
  for (size_t i = 0; i < r.energy_jkg.size(); ++i) {
    EXPECT_NEAR(p.at(r.energy_jkg[i]).drag_mps2, r.drag_mps2[i], 1e-12);
    EXPECT_NEAR(p.at(r.energy_jkg[i]).lod_vertical, r.lod_vertical[i], 1e-12);
  }
}

TEST(ReferenceProfile, ModelDerivativesAgreeWithSplineWhereTheProfileIsSmooth) {
  // A flown reference (constant 50-degree bank, samples every 1 s). After the drag peak D(E) is
  // smooth and densely sampled, so the spline derivatives are accurate there: the model
  // derivatives (3.25b, 3.30 at the reference states) must agree with them.
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const testing::FlightResult f =
      testing::fly_constant_bank(testing::FlightSetup{}, 50.0 * kDeg, 11.3 * kDeg, 23.3 * kDeg);
  const msg::ReferenceTrajectory ref = testing::reference_from(f, 10, 1);
  const GuidanceModel model = testing::guidance_model();
  const ReferenceProfile spline(ref);
  const ReferenceProfile exact(ref, &model);  // exact model sampling (window 0)
  ASSERT_EQ(spline.derivative_source(), DerivativeSource::Spline);
  ASSERT_EQ(exact.derivative_source(), DerivativeSource::Model);
  size_t ipk = 0;
  for (size_t i = 0; i < ref.drag_mps2.size(); ++i)
    if (ref.drag_mps2[i] > ref.drag_mps2[ipk]) ipk = i;
  double max_d1 = 0, max_d2 = 0, scale_d1 = 0, scale_d2 = 0;
  // Bank reversals of the reference (the lagged bank sweeps through lift-up within ~2 s) are
  // features the 1 s sampling does not resolve for the spline: skip 4 samples either side.
  auto near_reversal = [&](size_t i) {
    for (size_t k = i > 4 ? i - 4 : 0; k + 1 < ref.bank_rad.size() && k < i + 4; ++k)
      if ((ref.bank_rad[k] > 0) != (ref.bank_rad[k + 1] > 0)) return true;
    return false;
  };
  int compared = 0;
  for (size_t i = ipk + 5; i + 30 < ref.energy_jkg.size(); ++i) {
    if (near_reversal(i)) continue;
    ++compared;
    const double e = 0.5 * (ref.energy_jkg[i] + ref.energy_jkg[i + 1]);  // between samples
    const ReferencePoint a = spline.at(e), b = exact.at(e);
    EXPECT_EQ(a.drag_mps2, b.drag_mps2);
    EXPECT_EQ(a.lod_vertical, b.lod_vertical);
    max_d1 = std::fmax(max_d1, std::fabs(a.drag_d1 - b.drag_d1));
    max_d2 = std::fmax(max_d2, std::fabs(a.drag_d2 - b.drag_d2));
    scale_d1 = std::fmax(scale_d1, std::fabs(b.drag_d1));
    scale_d2 = std::fmax(scale_d2, std::fabs(b.drag_d2));
  }
  std::printf("model vs spline: D' %.1e, D'' %.1e (relative), %d points\n", max_d1 / scale_d1, max_d2 / scale_d2, compared);
  EXPECT_GT(compared, 60);
  EXPECT_LT(max_d1, 2e-4 * scale_d1);
  EXPECT_LT(max_d2, 5e-3 * scale_d2);
  // Outside the range both are held.
  EXPECT_EQ(exact.at(ref.energy_jkg.front() + 1.0).drag_d2, 0.0);
  EXPECT_EQ(exact.at(ref.energy_jkg.back() - 1.0).drag_d1, 0.0);
}

TEST(CheckReference, NamesEachDefect) {
  msg::ReferenceTrajectory r = analytic_reference(10);
  EXPECT_EQ(check_reference(r), ReferenceError::None);
  auto bad = r; bad.valid = false;
  EXPECT_EQ(check_reference(bad), ReferenceError::NotValid);
  bad = r; bad.drag_mps2.pop_back();
  EXPECT_EQ(check_reference(bad), ReferenceError::SizeMismatch);
  bad = analytic_reference(3);
  EXPECT_EQ(check_reference(bad), ReferenceError::TooFewPoints);
  bad = r; bad.lod_vertical[4] = std::nan("");
  EXPECT_EQ(check_reference(bad), ReferenceError::NotFinite);
  bad = r; bad.energy_jkg[5] = bad.energy_jkg[4];
  EXPECT_EQ(check_reference(bad), ReferenceError::EnergyNotDecreasing);
  bad = r; bad.drag_mps2[2] = 0.0;
  EXPECT_EQ(check_reference(bad), ReferenceError::DragNotPositive);
  EXPECT_STREQ(reference_error_text(ReferenceError::EnergyNotDecreasing),
               "energy_jkg is not strictly decreasing");
}

}  // namespace
}  // namespace gnc::guidance
