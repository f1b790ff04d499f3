// The online update's target (trajectory_update/online_update_target.hpp) against an independent
// construction with unit vectors in 3D: for a start rotated rigidly away from the reference's
// start, the moved target must lie on the great circle from the new start through the rotated
// target, at the real range to go.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "gnc/entry/parameters.hpp"
#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/trajectory_update/online_update_target.hpp"

namespace {

using namespace gnc;
using Vec = Eigen::Vector3d;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Vec unit(double lon, double lat) { return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)}; }
double lon_of(const Vec& v) { return std::atan2(v.y(), v.x()); }
double lat_of(const Vec& v) { return std::asin(v.z() / v.norm()); }

// Unit tangent at position r pointing to heading chi (clockwise from north).
Vec tangent(const Vec& r, double chi) {
  const Vec east = Vec::UnitZ().cross(r).normalized();
  const Vec north = r.cross(east);
  return std::cos(chi) * north + std::sin(chi) * east;
}
double heading_of(const Vec& r, const Vec& t) {
  const Vec east = Vec::UnitZ().cross(r).normalized();
  return std::atan2(t.dot(east), t.dot(r.cross(east)));
}

// Reference start (Table 6.1-like entry) and the Table 6.1 target.
Eigen::VectorXd reference_p() {
  models::EntryState e;
  e.h = 120e3;
  e.lon = 3.0 * kDeg;
  e.lat = 19.0 * kDeg;
  e.v = 5500.0;
  e.gamma = -11.0 * kDeg;
  e.chi = 63.0 * kDeg;
  return entry::nominal_parameters(e, entry::TerminalTarget{});
}

TEST(OnlineUpdateTarget, DestinationInvertsRangeAndBearing) {
  for (double b : {-170.0, -90.0, -10.0, 0.0, 35.0, 120.0}) {
    for (double d : {1e-4, 0.01, 0.2}) {
      double lon = 0.0, lat = 0.0;
      trajectory_update::destination(0.2, 0.4, b * kDeg, d, lon, lat);
      EXPECT_NEAR(guidance::central_angle(0.2, 0.4, lon, lat), d, 1e-13);
      EXPECT_NEAR(guidance::wrap_angle(guidance::bearing_to(0.2, 0.4, lon, lat) - b * kDeg), 0.0, 1e-9) << b << " " << d;
      EXPECT_NEAR(std::acos(unit(0.2, 0.4).dot(unit(lon, lat))), d, 1e-7);  // independent of haversine
    }
  }
}

TEST(OnlineUpdateTarget, StartOnTheReferenceKeepsTheTarget) {
  const Eigen::VectorXd pr = reference_p();
  Eigen::VectorXd p = pr;
  p[entry::kHs] += 1500.0;  // altitude, speed and flight-path errors do not move the target
  p[entry::kVs] -= 80.0;
  p[entry::kGammas] += 0.3 * kDeg;
  trajectory_update::keep_reference_crossrange(pr, p);
  EXPECT_NEAR(p[entry::kLonf], pr[entry::kLonf], 1e-14);
  EXPECT_NEAR(p[entry::kLatf], pr[entry::kLatf], 1e-14);
}

// Rigid rotations of the start (position and heading): the moved target is the point at the
// real range to go on the great circle from the rotated start through the rotated target.
TEST(OnlineUpdateTarget, RotatedStartKeepsTheReferenceGeometry) {
  const Eigen::VectorXd pr = reference_p();
  const Vec n = unit(pr[entry::kLons], pr[entry::kLats]);
  const Vec t = unit(pr[entry::kLonf], pr[entry::kLatf]);
  const Vec tn = tangent(n, pr[entry::kChis]);
  const Vec axes[] = {Vec(1, 2, 3).normalized(), n.cross(t).normalized(), t, Vec(-0.3, 0.9, 0.1).normalized()};
  for (const Vec& axis : axes) {
    for (double angle : {-0.02, 0.004, 0.03}) {
      const Eigen::AngleAxisd rot(angle, axis);
      const Vec s = rot * n, ts = rot * tn, tr = rot * t;
      Eigen::VectorXd p = pr;
      p[entry::kLons] = lon_of(s);
      p[entry::kLats] = lat_of(s);
      p[entry::kChis] = heading_of(s, ts);
      trajectory_update::keep_reference_crossrange(pr, p);
      const double rho = std::acos(s.dot(t));  // the real range to go
      const Vec dir = (tr - s.dot(tr) * s).normalized();  // towards the rotated target
      const Vec expected = std::cos(rho) * s + std::sin(rho) * dir;
      EXPECT_NEAR(p[entry::kLonf], lon_of(expected), 1e-9) << angle;
      EXPECT_NEAR(p[entry::kLatf], lat_of(expected), 1e-9) << angle;
    }
  }
}

// A pure cross-range offset of the start moves the target by about the same offset (the
// reference's geometry is kept), a pure downrange offset does not move it.
TEST(OnlineUpdateTarget, CrossrangeFollowsTheStartDownrangeDoesNot) {
  const Eigen::VectorXd pr = reference_p();
  const double b = guidance::bearing_to(pr[entry::kLons], pr[entry::kLats], pr[entry::kLonf], pr[entry::kLatf]);
  const double offset = 20e3 / 3396.2e3;  // 20 km on Mars
  Eigen::VectorXd p = pr;
  // start moved to the left of the track, heading parallel to the reference's at that point
  const Vec n = unit(pr[entry::kLons], pr[entry::kLats]);
  const Vec side = tangent(n, b - 90.0 * kDeg);
  const Vec s = std::cos(offset) * n + std::sin(offset) * side;
  const Eigen::AngleAxisd rot(offset, n.cross(side).normalized());
  p[entry::kLons] = lon_of(s);
  p[entry::kLats] = lat_of(s);
  p[entry::kChis] = heading_of(s, rot * tangent(n, pr[entry::kChis]));
  trajectory_update::keep_reference_crossrange(pr, p);
  const double moved = guidance::central_angle(pr[entry::kLonf], pr[entry::kLatf], p[entry::kLonf], p[entry::kLatf]);
  EXPECT_NEAR(moved / offset, 1.0, 0.05);

  Eigen::VectorXd q = pr;  // 30 km closer along the great circle to the target
  const Vec along = tangent(n, b);
  const Vec s2 = std::cos(offset * 1.5) * n + std::sin(offset * 1.5) * along;
  const Eigen::AngleAxisd rot2(offset * 1.5, n.cross(along).normalized());
  q[entry::kLons] = lon_of(s2);
  q[entry::kLats] = lat_of(s2);
  q[entry::kChis] = heading_of(s2, rot2 * tangent(n, pr[entry::kChis]));
  trajectory_update::keep_reference_crossrange(pr, q);
  EXPECT_LT(guidance::central_angle(pr[entry::kLonf], pr[entry::kLatf], q[entry::kLonf], q[entry::kLatf]), 1e-9);
}

}  // namespace
