// Mars constants (Table 2.2), J2 for the simulation, Sutton-Graves constant (2.26), Earth
// gravity for the load factor (2.28), and the Planet value type that switches rotation and J2.
#pragma once

namespace gnc::models {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

constexpr double kMarsRadius = 3393940.0;       // r_M [m], Table 2.2
constexpr double kMarsMu = 4.28282829e13;       // mu_M [m^3/s^2], Table 2.2
constexpr double kMarsOmega = 7.088218e-5;      // Omega_M [rad/s], Table 2.2
constexpr double kMarsJ2 = 1.96045e-3;          // J2 (simulation only; reference radius r_M)
constexpr double kSuttonGravesMars = 1.9027e-4; // k_p [sqrt(kg)/m], (2.26)
constexpr double kEarthGravity = 9.80665;       // g_E [m/s^2], (2.28)

// The planet as seen by a model. The guidance model is non-rotating without J2
// (Planet::guidance()); the simulation switches both on (Planet::simulation()).
struct Planet {
  double radius = kMarsRadius;
  double mu = kMarsMu;
  double omega = kMarsOmega;  // used only when rotation is true
  double j2 = kMarsJ2;        // used only when j2_on is true
  bool rotation = true;
  bool j2_on = true;

  // Effective rotation rate and J2 (zero when switched off).
  constexpr double rate() const { return rotation ? omega : 0.0; }
  constexpr double j2_coefficient() const { return j2_on ? j2 : 0.0; }

  static constexpr Planet simulation() { return Planet{}; }
  static constexpr Planet guidance() {
    Planet p{};
    p.rotation = false;
    p.j2_on = false;
    return p;
  }
  static constexpr Planet rotating_central() {
    Planet p{};
    p.j2_on = false;
    return p;
  }
};

}  // namespace gnc::models
