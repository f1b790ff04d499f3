// Time-domain equations of motion against an independent Cartesian inertial computation,
// against the thesis's (2.17), and energy conservation without drag.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "gnc/models/autodiff.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/rk4.hpp"
#include "test_models.hpp"

namespace gm = gnc::models;
using gm::StateVector;
using gm::Vector3;

namespace {

// Planet-fixed (PCPF) position and NED basis of the state x; PCI = PCPF rotated by W t about z.
template <class S>
Eigen::Matrix<S, 3, 3> rot_z(const S& a) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<S, 3, 3> R;
  R << cos(a), -sin(a), S(0.0) * a, sin(a), cos(a), S(0.0) * a, S(0.0) * a, S(0.0) * a, S(1.0) + 0.0 * a;
  return R;
}

struct Ned {
  Eigen::Vector3d n, e, d;
};
Ned ned_basis(double lon, double lat) {
  Ned b;
  b.n << -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat);
  b.e << -std::sin(lon), std::cos(lon), 0.0;
  b.d << -std::cos(lat) * std::cos(lon), -std::cos(lat) * std::sin(lon), -std::sin(lat);
  return b;
}

// Spherical state from inertial position and velocity at time t (any scalar type).
template <class S>
StateVector<S> state_from_inertial(const gm::Planet& p, const Vector3<S>& rI, const Vector3<S>& vI,
                                   const S& t) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double w = p.rate();
  const Eigen::Matrix<S, 3, 3> RT = rot_z(S(-w * t));
  const Vector3<S> r = RT * rI;
  Vector3<S> om;
  om << S(0.0) * t, S(0.0) * t, S(w) + 0.0 * t;
  const Vector3<S> v = RT * vI - om.cross(r);
  const S rn = sqrt(r.squaredNorm());
  const S lon = atan2(r[1], r[0]);
  const S lat = atan2(r[2], sqrt(r[0] * r[0] + r[1] * r[1]));
  const S sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
  const S vn = -sl * co * v[0] - sl * so * v[1] + cl * v[2];
  const S ve = -so * v[0] + co * v[1];
  const S vd = -cl * co * v[0] - cl * so * v[1] - sl * v[2];
  StateVector<S> x;
  x << rn - p.radius, lon, lat, sqrt(v.squaredNorm()), atan2(-vd, sqrt(vn * vn + ve * ve)), atan2(ve, vn);
  return x;
}

// Inertial acceleration: Cartesian J2 gravity + aerodynamic force from the air-relative velocity.
template <class Model>
Eigen::Vector3d inertial_acceleration(const Model& m, const StateVector<double>& x, double sigma,
                                      const Eigen::Vector3d& wind_ned, double t, Eigen::Vector3d* rI,
                                      Eigen::Vector3d* vI) {
  const gm::Planet& p = m.planet;
  const double w = p.rate();
  const Ned b = ned_basis(x[gm::kLon], x[gm::kLat]);
  const double r = p.radius + x[gm::kH];
  const Eigen::Vector3d rF = -r * b.d;
  const double v = x[gm::kV], g = x[gm::kGamma], chi = x[gm::kChi];
  const Eigen::Vector3d vF = v * std::cos(g) * std::cos(chi) * b.n + v * std::cos(g) * std::sin(chi) * b.e -
                             v * std::sin(g) * b.d;
  const Eigen::Matrix3d R = rot_z(w * t);
  *rI = R * rF;
  *vI = R * (vF + Eigen::Vector3d(0, 0, w).cross(rF));
  // Gravity: gradient of mu/r (1 - J2 (R/r)^2 P2(z/r)) in Cartesian form.
  const double j2 = p.j2_coefficient(), k = 1.5 * j2 * (p.radius / r) * (p.radius / r);
  const double zr2 = (rF[2] / r) * (rF[2] / r), g0 = p.mu / (r * r * r);
  const Eigen::Vector3d gF(-g0 * rF[0] * (1 - k * (5 * zr2 - 1)), -g0 * rF[1] * (1 - k * (5 * zr2 - 1)),
                           -g0 * rF[2] * (1 - k * (5 * zr2 - 3)));
  // Aerodynamics: air velocity, drag against it, lift perpendicular, banked about it by sigma.
  const Eigen::Vector3d va = vF - (wind_ned[0] * b.n + wind_ned[1] * b.e + wind_ned[2] * b.d);
  const double van = va.norm();
  const auto atm = m.atmosphere.eval(x[gm::kH]);
  const auto co = m.aero.eval(van / atm.c);
  const double q = 0.5 * atm.rho * van * van * m.vehicle.area / m.vehicle.mass;
  const Eigen::Vector3d ea = va / van, up = -b.d;
  const Eigen::Vector3d l0 = ea.cross(up.cross(ea)).normalized();  // up, perpendicular to ea
  // Rodrigues rotation of l0 about ea by sigma (l0 is perpendicular to ea).
  const Eigen::Vector3d l = std::cos(sigma) * l0 + std::sin(sigma) * ea.cross(l0);
  const Eigen::Vector3d aF = gF - q * co.cd * ea + q * co.cl * l;
  return R * aF;
}

// State rates by differentiating the spherical state along the Cartesian motion (AD, exact).
template <class Model>
StateVector<double> cartesian_rates(const Model& m, const StateVector<double>& x, double sigma,
                                    const Eigen::Vector3d& wind, double t) {
  Eigen::Vector3d rI, vI;
  const Eigen::Vector3d aI = inertial_acceleration(m, x, sigma, wind, t, &rI, &vI);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const AD eps(0.0, 1, 0);
  Vector3<AD> r, v;
  for (int i = 0; i < 3; ++i) {
    r[i] = rI[i] + eps * vI[i];
    v[i] = vI[i] + eps * aI[i];
  }
  const StateVector<AD> s = state_from_inertial(m.planet, r, v, AD(t + eps));
  StateVector<double> d;
  for (int i = 0; i < 6; ++i) d[i] = s[i].derivatives()[0];
  return d;
}

}  // namespace

TEST(EomTime, MatchesCartesianInertialComputationWithRotationJ2AndWind) {
  std::mt19937_64 rng(20170101);
  const auto m = gm::test::perturbed_model(gm::Planet::simulation());
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const StateVector<double> x = gm::test::random_state(rng);
    const double sigma = gm::test::uniform(rng, -3.1, 3.1);
    Vector3<double> wind(gm::test::uniform(rng, -80, 80), gm::test::uniform(rng, -80, 80),
                         gm::test::uniform(rng, -10, 10));
    const double t = gm::test::uniform(rng, 0.0, 2000.0);
    const StateVector<double> a = gm::time_rates(m, x, sigma, wind);
    const StateVector<double> b = cartesian_rates(m, x, sigma, wind, t);
    // Scale per component: the magnitude of the rate or the typical size of its terms.
    const double scale[6] = {x[3], x[3] / 3.4e6, x[3] / 3.4e6, 4.0, 4.0 / x[3], 4.0 / x[3]};
    for (int i = 0; i < 6; ++i) {
      const double rel = std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), scale[i]);
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-8) << "component " << i << " sample " << k << ": " << a[i] << " vs " << b[i];
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// With zero wind and central gravity the rates are the thesis's (2.15) and (2.17), with the
// centrifugal bracket of (2.17b) as cos g cos phi + sin g sin phi cos chi (sign corrected).
TEST(EomTime, ReducesTo217WithoutWindAndJ2) {
  std::mt19937_64 rng(7);
  for (bool rotating : {true, false}) {
    const gm::Planet p = rotating ? gm::Planet::rotating_central() : gm::Planet::guidance();
    const auto m = gm::test::nominal_model(p);
    for (int k = 0; k < 50; ++k) {
      const StateVector<double> x = gm::test::random_state(rng);
      const double s = gm::test::uniform(rng, -3.0, 3.0);
      const StateVector<double> a = gm::time_rates(m, x, s);
      const auto as = gm::aero_state(m, x, Vector3<double>(Vector3<double>::Zero()));
      const double D = as.drag, L = as.lift, W = p.rate();
      const double r = p.radius + x[0], phi = x[2], v = x[3], g = x[4], chi = x[5];
      const double gr = p.mu / (r * r);
      StateVector<double> e;
      e[0] = v * std::sin(g);
      e[1] = v * std::cos(g) * std::sin(chi) / (r * std::cos(phi));
      e[2] = v * std::cos(g) * std::cos(chi) / r;
      e[3] = -D - gr * std::sin(g) +
             W * W * r * std::cos(phi) * (std::sin(g) * std::cos(phi) - std::sin(phi) * std::cos(g) * std::cos(chi));
      e[4] = L / v * std::cos(s) + (v / r - gr / v) * std::cos(g) + 2 * W * std::cos(phi) * std::sin(chi) +
             W * W * r / v * std::cos(phi) * (std::cos(g) * std::cos(phi) + std::sin(g) * std::sin(phi) * std::cos(chi));
      e[5] = L * std::sin(s) / (v * std::cos(g)) + v / r * std::cos(g) * std::sin(chi) * std::tan(phi) -
             2 * W * (std::tan(g) * std::cos(phi) * std::cos(chi) - std::sin(phi)) +
             W * W * r / (v * std::cos(g)) * std::sin(phi) * std::cos(phi) * std::sin(chi);
      for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(a[i], e[i], 1e-10 * std::max(1.0, std::abs(e[i]))) << i << " rotating=" << rotating;
    }
  }
}

// Drag off (no aerodynamic force), no rotation, no J2: the energy (2.20) is conserved. Over
// 3 h of orbital flight at 0.5 s steps RK4 keeps it to 1e-9 relative.
TEST(EomTime, EnergyConservedWithoutDrag) {
  const gm::Planet p = gm::Planet::guidance();
  StateVector<double> x;
  x << 120e3, 0.1, 0.2, 3300.0, 0.05, 1.2;
  const Vector3<double> zero = Vector3<double>::Zero();
  const auto f = [&](double, const StateVector<double>& s) { return gm::time_rates_from_aero(p, s, zero); };
  const double E0 = gm::specific_energy(p, x[0], x[3]);
  double worst = 0.0;
  for (int i = 0; i < 21600; ++i) {
    x = gm::rk4_step(f, 0.5 * i, x, 0.5);
    worst = std::max(worst, std::abs(gm::specific_energy(p, x[0], x[3]) / E0 - 1.0));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(x[0], 0.0);  // stayed in orbit (sanity of the set-up)
}

// With drag the energy rate of the time-domain rates is dE/dt = -v D (2.21) on a non-rotating
// planet.
TEST(EomTime, EnergyRateIsMinusVD) {
  const gm::Planet p = gm::Planet::guidance();
  const auto m = gm::test::nominal_model(p);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    const StateVector<double> x = gm::test::random_state(rng);
    const StateVector<double> d = gm::time_rates(m, x, 0.4);
    const double r = p.radius + x[0];
    const double Edot = x[3] * d[3] + p.mu / (r * r) * d[0];  // (2.21)
    const auto as = gm::aero_state(m, x, Vector3<double>(Vector3<double>::Zero()));
    EXPECT_NEAR(Edot, gm::energy_rate_nonrotating(x[3], as.drag), 1e-9 * x[3] * as.drag + 1e-12);
  }
}
