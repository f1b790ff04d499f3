// The project's physical atmosphere model that produces the tabulated atmospheres at start-up
// (docs/models.md): a CO2 atmosphere with a piecewise-linear temperature profile T(h), in
// hydrostatic equilibrium with altitude-dependent central gravity g(h) = mu/(r_M + h)^2:
//   dp/dh = -rho g,  rho = p / (R T),  c = sqrt(gamma R T),
// integrated on a fine grid and tabulated every 1 km from 0 to 130 km.
// Variants: nominal, cold_clear, warm_dusty (parameters in atmosphere_model.cpp, calibration
// in docs/models.md).
#pragma once

#include <string>
#include <vector>

#include "gnc/models/atmosphere.hpp"
#include "gnc/models/constants.hpp"

namespace gnc::models {

constexpr double kCo2GasConstant = 188.92;  // R [J/(kg K)]
constexpr double kCo2Gamma = 1.29;          // ratio of specific heats (cold CO2)

enum class AtmosphereVariant { Nominal, ColdClear, WarmDusty };

// "nominal", "cold_clear", "warm_dusty".
const char* to_string(AtmosphereVariant v);
// Parses the names above; returns false for anything else.
bool parse_atmosphere_variant(const std::string& name, AtmosphereVariant* out);

struct TemperatureNode {
  double altitude_m;
  double temperature_k;
};

struct AtmosphereModel {
  double surface_pressure_pa = 0.0;
  std::vector<TemperatureNode> temperature;  // piecewise linear, held constant outside
  double gas_constant = kCo2GasConstant;
  double gamma = kCo2Gamma;
  double top_altitude_m = 130e3;
  double table_step_m = 1000.0;
  double integration_step_m = 10.0;

  // Temperature at altitude h (linear between nodes).
  double temperature_at(double h) const;
};

// The documented parameters of a variant.
AtmosphereModel atmosphere_model(AtmosphereVariant v);

// Integrates the model into a table (central gravity of planet). Returns false on invalid
// parameters (message in *error).
bool build_atmosphere(const AtmosphereModel& model, const Planet& planet, AtmosphereTable* out,
                      std::string* error = nullptr);

// The table of a variant (built with Planet::guidance() gravity, i.e. central).
AtmosphereTable make_atmosphere(AtmosphereVariant v);

}  // namespace gnc::models
