#include "gnc/guidance/tracking_gains.hpp"

namespace gnc::guidance {

TrackingGains tracking_gains(double omega, double zeta, double ratio) {
  const double p = ratio * omega;
  TrackingGains g;
  g.kp = omega * omega + 2.0 * zeta * omega * p;
  g.kd = -(2.0 * zeta * omega + p);
  g.ki = -p * omega * omega;
  return g;
}

}  // namespace gnc::guidance
