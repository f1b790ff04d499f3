#include "gnc/trajectory_update/online_update_target.hpp"

#include <cmath>

#include "gnc/entry/parameters.hpp"
#include "gnc/guidance/lateral_logic.hpp"

namespace gnc::trajectory_update {

void destination(double lon, double lat, double bearing, double d, double& lon_out, double& lat_out) {
  const double sl = std::sin(lat), cl = std::cos(lat), sd = std::sin(d), cd = std::cos(d);
  const double s2 = sl * cd + cl * sd * std::cos(bearing);
  lat_out = std::asin(s2 < -1.0 ? -1.0 : s2 > 1.0 ? 1.0 : s2);
  lon_out = lon + std::atan2(std::sin(bearing) * sd * cl, cd - sl * s2);
}

void keep_reference_crossrange(const Eigen::VectorXd& pr, Eigen::VectorXd& p) {
  using namespace entry;
  const double lon_t = p[kLonf], lat_t = p[kLatf];
  const double rho = guidance::central_angle(p[kLons], p[kLats], lon_t, lat_t);
  const double beta = guidance::bearing_to(pr[kLons], pr[kLats], lon_t, lat_t) - pr[kChis];
  destination(p[kLons], p[kLats], p[kChis] + beta, rho, p[kLonf], p[kLatf]);
}

}  // namespace gnc::trajectory_update
