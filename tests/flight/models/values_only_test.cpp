// The value-only evaluations of the guidance right-hand side: CubicSpline::value_at against a
// cubic it must reproduce (and its linear or clamped continuation outside the knots), and equal
// to eval_at(...).f; AtmosphereTable::density_sound against eval(...).rho and .c and
// AeroTable::coefficients against eval(...).cd and .cl, bit for bit, inside the tables, at the
// knots and on both sides outside.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/cubic_spline.hpp"

namespace gm = gnc::models;

namespace {

// Points from below the first knot to above the last: random, every knot and its neighbours.
std::vector<double> probes(const std::vector<double>& knots, unsigned seed) {
  const double lo = knots.front(), hi = knots.back(), span = hi - lo;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(lo - 0.2 * span, hi + 0.2 * span);
  std::vector<double> v;
  for (int k = 0; k < 3000; ++k) v.push_back(u(g));
  for (double x : knots) {
    v.push_back(x);
    v.push_back(std::nextafter(x, -INFINITY));
    v.push_back(std::nextafter(x, INFINITY));
  }
  return v;
}

}  // namespace

TEST(ValuesOnly, SplineValueReproducesACubicAndItsExtrapolations) {
  // A not-a-knot spline reproduces any cubic exactly (up to rounding): the independent reference.
  const auto p = [](double x) { return 0.3 - 1.1 * x + 0.25 * x * x - 0.02 * x * x * x; };
  const auto dp = [](double x) { return -1.1 + 0.5 * x - 0.06 * x * x; };
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i) {
    x.push_back(i * 0.7 + 0.05 * (i % 3));  // uneven knots
    y.push_back(p(x.back()));
  }
  const double x0 = x.front(), x1 = x.back();
  for (gm::Extrapolation e : {gm::Extrapolation::Linear, gm::Extrapolation::Clamp}) {
    gm::CubicSpline s;
    ASSERT_TRUE(s.fit(x, y, e));
    int below = 0, above = 0;
    for (double v : probes(x, 3)) {
      const gm::CubicSpline::Location w = s.locate(v);
      const double f = s.value_at(w, v);
      ASSERT_EQ(f, s.eval_at(w, v).f) << "x = " << v;
      ASSERT_EQ(s.value(v), f) << "x = " << v;
      double ref = p(v);
      if (v < x0) ref = e == gm::Extrapolation::Clamp ? p(x0) : p(x0) + dp(x0) * (v - x0);
      if (v > x1) ref = e == gm::Extrapolation::Clamp ? p(x1) : p(x1) + dp(x1) * (v - x1);
      below += v < x0;
      above += v > x1;
      ASSERT_NEAR(f, ref, 1e-12 * (1.0 + std::fabs(ref))) << "x = " << v;
    }
    for (std::size_t i = 0; i + 1 < x.size(); ++i) ASSERT_EQ(s.value(x[i]), y[i]) << "knot " << i;  // a_i = y_i
    EXPECT_GT(below, 200);
    EXPECT_GT(above, 200);
  }
}

TEST(ValuesOnly, DensityAndSoundSpeedEqualTheAtmosphereEvaluation) {
  for (gm::AtmosphereVariant variant :
       {gm::AtmosphereVariant::Nominal, gm::AtmosphereVariant::ColdClear, gm::AtmosphereVariant::WarmDusty}) {
    const gm::AtmosphereTable t = gm::make_atmosphere(variant);
    for (double h : probes(t.altitudes(), 5)) {
      const gm::DensitySound<double> a = t.density_sound(h);
      const gm::AtmosphereValue<double> b = t.eval(h);
      ASSERT_EQ(a.rho, b.rho) << "h = " << h;
      ASSERT_EQ(a.c, b.c) << "h = " << h;
    }
  }
}

TEST(ValuesOnly, CoefficientsEqualTheAerodynamicEvaluation) {
  const gm::AeroTable t = gm::AeroTable::representative();
  for (double m : probes(t.machs(), 7)) {
    const gm::AeroCoefficients<double> a = t.coefficients(m);
    const gm::AeroValue<double> b = t.eval(m);
    ASSERT_EQ(a.cd, b.cd) << "Mach " << m;
    ASSERT_EQ(a.cl, b.cl) << "Mach " << m;
  }
}
