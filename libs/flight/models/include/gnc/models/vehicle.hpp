// Capsule reference parameters (Table 2.1).
#pragma once

namespace gnc::models {

struct Vehicle {
  double mass = 1050.0;        // m [kg]
  double diameter = 2.8;       // d [m]
  double nose_radius = 0.7;    // r_n [m], (2.26)
  double area = 6.1575;        // S [m^2], reference area of (2.2)
};

}  // namespace gnc::models
