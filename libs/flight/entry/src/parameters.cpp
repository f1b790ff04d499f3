#include "gnc/entry/parameters.hpp"

namespace gnc::entry {

const char* parameter_name(int j) {
  static const char* names[kNumParams] = {"dL",      "dD",      "dm",  "h_s",      "lambda_s", "phi_s",
                                          "v_s",     "gamma_s", "chi_s", "h_f",    "lambda_f", "phi_f"};
  return j >= 0 && j < kNumParams ? names[j] : "?";
}

const char* parameter_unit(int j) {
  static const char* units[kNumParams] = {"-", "-", "kg", "m", "rad", "rad", "m/s", "rad", "rad", "m", "rad", "rad"};
  return j >= 0 && j < kNumParams ? units[j] : "?";
}

Eigen::VectorXd nominal_parameters(const models::EntryState& e, const TerminalTarget& t) {
  Eigen::VectorXd p(kNumParams);
  p << 0.0, 0.0, 0.0, e.h, e.lon, e.lat, e.v, e.gamma, e.chi, t.h, t.lon, t.lat;
  return p;
}

Eigen::VectorXd parameters_from_estimate(const msg::NavEstimate& n, const TerminalTarget& t, double) {
  Eigen::VectorXd p(kNumParams);
  // The mass factor folded into the aerodynamic ones, dm = 0 (parameters.hpp).
  p << n.lift_factor / n.mass_factor - 1.0, n.drag_factor / n.mass_factor - 1.0, 0.0, n.altitude_m, n.longitude_rad,
      n.latitude_rad, n.velocity_mps, n.flight_path_rad, n.heading_rad, t.h, t.lon, t.lat;
  return p;
}

}  // namespace gnc::entry
