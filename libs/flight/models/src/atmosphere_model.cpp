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
  // Nominal: temperature nodes every 10 km, calibrated (least squares in ln rho, with a
  // smoothness penalty) so that the density follows the Mars-GRAM-derived mean profile within a
  // few percent from 0 to 125 km (surface pressure fitted too; docs/models.md).
  m.surface_pressure_pa = 547.0;
  m.temperature = {{0e3, 218.0},   {10e3, 192.0},  {20e3, 176.0},  {30e3, 161.0},
                   {40e3, 150.0},  {50e3, 156.0},  {60e3, 185.0},  {70e3, 145.0},
                   {80e3, 118.0},  {90e3, 110.0},  {100e3, 114.0}, {110e3, 122.0},
                   {120e3, 142.0}, {130e3, 156.0}};
  // Cold-clear / warm-dusty: the whole profile 4 % colder / warmer at the same surface pressure.
  // The density at 10 km barely moves (there h is close to one scale height, where the 1/T of the
  // gas law and the longer scale height cancel) while the density aloft changes strongly
  // (x0.54 / x1.75 at 120 km).
  if (v == AtmosphereVariant::ColdClear) {
    for (TemperatureNode& n : m.temperature) n.temperature_k *= 0.96;
  } else if (v == AtmosphereVariant::WarmDusty) {
    for (TemperatureNode& n : m.temperature) n.temperature_k *= 1.04;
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
  // d ln p / dh = -g(h) / (R T(h)), g = mu/(r_M + h)^2 (2.7); the right side does not depend
  // on p, so each fine step is a Simpson quadrature.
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
      ln_p += dh / 6.0 * (rate(z) + 4.0 * rate(z + 0.5 * dh) + rate(z + dh));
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
