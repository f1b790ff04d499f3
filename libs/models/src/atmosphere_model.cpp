// The physical atmosphere model (atmosphere_model.hpp) and its variant parameters.
// Calibration and the reasoning behind the numbers: docs/models.md.
#include "gnc/models/atmosphere_model.hpp"

#include <cmath>

namespace gnc::models {

const char* to_string(AtmosphereVariant v) {
  switch (v) {
    case AtmosphereVariant::Nominal: return "nominal";
    case AtmosphereVariant::ColdClear: return "cold_clear";
    case AtmosphereVariant::WarmDusty: return "warm_dusty";
  }
  return "unknown";
}

bool parse_atmosphere_variant(const std::string& name, AtmosphereVariant* out) {
  for (AtmosphereVariant v : {AtmosphereVariant::Nominal, AtmosphereVariant::ColdClear,
                              AtmosphereVariant::WarmDusty}) {
    if (name == to_string(v)) {
      *out = v;
      return true;
    }
  }
  return false;
}

double AtmosphereModel::temperature_at(double h) const {
  const std::size_t n = temperature.size();
  if (h <= temperature.front().altitude_m) return temperature.front().temperature_k;
  if (h >= temperature.back().altitude_m) return temperature.back().temperature_k;
  std::size_t i = 1;
  while (temperature[i].altitude_m < h && i + 1 < n) ++i;
  const TemperatureNode& a = temperature[i - 1];
  const TemperatureNode& b = temperature[i];
  const double t = (h - a.altitude_m) / (b.altitude_m - a.altitude_m);
  return a.temperature_k + t * (b.temperature_k - a.temperature_k);
}

AtmosphereModel atmosphere_model(AtmosphereVariant v) {
  AtmosphereModel m;
  // Nominal: temperature nodes (km, K) shaped after a mean low-latitude Martian profile.
  m.surface_pressure_pa = 560.0;
  m.temperature = {{0e3, 227.0},  {10e3, 198.0}, {25e3, 166.0}, {45e3, 134.0},
                   {60e3, 143.0}, {70e3, 146.0}, {90e3, 122.0}, {100e3, 118.0},
                   {115e3, 135.0}, {130e3, 150.0}};
  if (v == AtmosphereVariant::ColdClear) {
    for (TemperatureNode& n : m.temperature) n.temperature_k *= 0.93;
  } else if (v == AtmosphereVariant::WarmDusty) {
    for (TemperatureNode& n : m.temperature) n.temperature_k *= 1.07;
  }
  return m;
}

bool build_atmosphere(const AtmosphereModel& m, const Planet& planet, AtmosphereTable* out,
                      std::string* error) {
  const auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (m.temperature.size() < 1) return fail("atmosphere model: no temperature nodes");
  for (std::size_t i = 0; i < m.temperature.size(); ++i) {
    if (!(m.temperature[i].temperature_k > 0.0)) return fail("atmosphere model: temperature <= 0");
    if (i > 0 && !(m.temperature[i].altitude_m > m.temperature[i - 1].altitude_m))
      return fail("atmosphere model: temperature nodes not increasing in altitude");
  }
  if (!(m.surface_pressure_pa > 0.0) || !(m.gas_constant > 0.0) || !(m.gamma > 1.0) ||
      !(m.top_altitude_m > 0.0) || !(m.table_step_m > 0.0) || !(m.integration_step_m > 0.0))
    return fail("atmosphere model: non-positive parameter");
  const long rows = static_cast<long>(std::floor(m.top_altitude_m / m.table_step_m + 0.5)) + 1;
  const long sub = static_cast<long>(std::ceil(m.table_step_m / m.integration_step_m));
  // d ln p / dh = -g(h) / (R T(h)), g = mu/(r_M + h)^2 (2.7); RK4 in h on the fine grid.
  const auto rate = [&](double h) {
    const double r = planet.radius + h;
    return -(planet.mu / (r * r)) / (m.gas_constant * m.temperature_at(h));
  };
  std::vector<double> hs, rho, c;
  double ln_p = std::log(m.surface_pressure_pa);
  for (long k = 0; k < rows; ++k) {
    const double h = static_cast<double>(k) * m.table_step_m;
    const double T = m.temperature_at(h);
    hs.push_back(h);
    rho.push_back(std::exp(ln_p) / (m.gas_constant * T));  // ideal gas
    c.push_back(std::sqrt(m.gamma * m.gas_constant * T));  // c = sqrt(gamma R T)
    const double dh = m.table_step_m / static_cast<double>(sub);
    for (long j = 0; j < sub; ++j) {
      const double z = h + static_cast<double>(j) * dh;
      const double k1 = rate(z), k2 = rate(z + 0.5 * dh), k3 = k2, k4 = rate(z + dh);
      ln_p += dh / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return out->fit(hs, rho, c, error);
}

AtmosphereTable make_atmosphere(AtmosphereVariant v) {
  AtmosphereTable t;
  build_atmosphere(atmosphere_model(v), Planet::guidance(), &t);
  return t;
}

}  // namespace gnc::models
