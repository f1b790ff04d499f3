#include "gnc/sim/environment_simulation.hpp"

#include <cmath>
#include <stdexcept>

#include "gnc/guidance/lateral_logic.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/csv_loaders.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/path_constraints.hpp"

namespace gnc::sim {

namespace {
constexpr double kDeg = models::kDegToRad;
constexpr uint64_t kImuStream = 1;

// Absolute tolerance scales per state component (docs/simulation.md).
Eigen::VectorXd atol_scales() {
  Eigen::VectorXd s(kSimStateSize);
  s << 1e4, 1.0, 1.0, 1e3, 1.0, 1.0, 1.0, 1.0, 1.0;
  return s;
}
}  // namespace

TruthModel make_truth_model(const scenario::Scenario& s) {
  const models::Planet planet = scenario_planet(s);
  models::Vehicle vehicle;
  vehicle.mass = s.vehicle.mass_kg + s.perturbations.mass_kg;
  vehicle.area = s.vehicle.reference_area_m2;
  vehicle.nose_radius = s.vehicle.nose_radius_m;

  models::AtmospherePerturbation ap;
  ap.blend = s.atmosphere.blend;
  if (ap.blend == 0.0 && s.atmosphere.variant == scenario::AtmosphereVariant::ColdClear) ap.blend = -1.0;
  if (ap.blend == 0.0 && s.atmosphere.variant == scenario::AtmosphereVariant::WarmDusty) ap.blend = 1.0;
  ap.amplitude_entry = s.atmosphere.density_sine.amplitude_entry;
  ap.amplitude_chute = s.atmosphere.density_sine.amplitude_chute;
  ap.altitude_entry = s.entry.altitude_m;
  ap.altitude_chute = s.target.altitude_m;
  ap.wavelength = s.atmosphere.density_sine.wavelength_m;
  ap.phase = s.atmosphere.density_sine.phase_deg * kDeg;
  models::PerturbedAtmosphere atmosphere;
  if (s.atmosphere.table == "builtin") {
    atmosphere = models::PerturbedAtmosphere(models::make_atmosphere(models::AtmosphereVariant::ColdClear),
                                             models::make_atmosphere(models::AtmosphereVariant::Nominal),
                                             models::make_atmosphere(models::AtmosphereVariant::WarmDusty), ap);
  } else {
    // A user table has no cold/warm variants: the blend has no effect (docs/scenario.md).
    const models::AtmosphereTable t = models::load_atmosphere_csv(s.atmosphere.table);
    ap.blend = 0.0;
    atmosphere = models::PerturbedAtmosphere(t, t, t, ap);
  }

  models::AeroPerturbation pp;
  pp.cd_scale = s.aerodynamics.cd_scale;
  pp.cl_scale = s.aerodynamics.cl_scale;
  pp.cd_amplitude = s.aerodynamics.cd_sine.amplitude;
  pp.cd_wavelength = s.aerodynamics.cd_sine.wavelength_mach;
  pp.cd_phase = s.aerodynamics.cd_sine.phase_deg * kDeg;
  pp.cl_amplitude = s.aerodynamics.cl_sine.amplitude;
  pp.cl_wavelength = s.aerodynamics.cl_sine.wavelength_mach;
  pp.cl_phase = s.aerodynamics.cl_sine.phase_deg * kDeg;
  const models::AeroTable table = s.aerodynamics.table == "builtin"
                                      ? models::AeroTable::representative()
                                      : models::load_aero_csv(s.aerodynamics.table);
  return models::make_entry_model(planet, vehicle, atmosphere, models::PerturbedAero(table, pp));
}

WindProfile make_wind(const scenario::Scenario& s) {
  switch (s.wind.model) {
    case scenario::WindModel::None: return WindProfile();
    case scenario::WindModel::Constant: return WindProfile::constant(s.wind.north_mps, s.wind.east_mps);
    case scenario::WindModel::Table: return WindProfile::load_csv(s.wind.table);
    case scenario::WindModel::Sine: {
      WindSineProfile p;
      p.amplitude_entry_mps = s.wind.sine.amplitude_entry_mps;
      p.amplitude_chute_mps = s.wind.sine.amplitude_chute_mps;
      p.altitude_entry_m = s.entry.altitude_m;
      p.altitude_chute_m = s.target.altitude_m;
      p.wavelength_m = s.wind.sine.wavelength_m;
      p.phase_rad = s.wind.sine.phase_deg * kDeg;
      p.direction_rad = s.wind.sine.direction_deg * kDeg;
      return WindProfile::sine(p);
    }
  }
  return WindProfile();
}

EnvironmentSimulation::EnvironmentSimulation(const scenario::Scenario& s)
    : model_(make_truth_model(s)),
      wind_(make_wind(s)),
      attitude_(make_attitude_config(s.attitude)),
      step_s_(1.0 / s.simulation.rate_hz),
      bank_cmd_(s.attitude.initial_bank_deg * kDeg),
      imu_drag_sigma_(s.imu.drag_noise_mps2),
      imu_lift_sigma_(s.imu.lift_noise_mps2),
      imu_noise_(random::derive_seed(s.seed, kImuStream)),
      integrator_(kSimStateSize, [this](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) { rhs(x, dx); },
                  CvodeTolerances{s.simulation.rtol, atol_scales() * s.simulation.atol}) {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(kSimStateSize);
  x0.head<6>() = entry_state(s);
  x0[kBank] = bank_cmd_;
  integrator_.reset(0.0, x0);
}

void EnvironmentSimulation::rhs(const Eigen::VectorXd& x, Eigen::VectorXd& dx) const {
  const SimState xs = x;
  dx = truth_rates(model_, wind_.at(xs[models::kH]), attitude_, bank_cmd_, xs);  // (2.15, 2.17)
}

msg::TruthState EnvironmentSimulation::truth() const {
  const Eigen::VectorXd& x = integrator_.state();
  const models::StateVector<double> xs = x.head<6>();
  const models::AeroState<double> a = models::aero_state(model_, xs, wind_.at(xs[models::kH]));
  msg::TruthState t;
  t.tick = tick_;
  t.time_s = time_s();
  t.altitude_m = xs[models::kH];
  t.longitude_rad = xs[models::kLon];
  t.latitude_rad = xs[models::kLat];
  t.velocity_mps = xs[models::kV];
  t.flight_path_rad = xs[models::kGamma];
  t.heading_rad = xs[models::kChi];
  t.bank_rad = guidance::wrap_angle(x[kBank]);
  t.bank_rate_rps = x[kBankRate];
  t.bank_cmd_rad = bank_cmd_;
  t.mass_kg = model_.vehicle.mass;
  t.drag_mps2 = a.drag;
  t.lift_mps2 = a.lift;
  t.energy_jkg = models::specific_energy(model_.planet, t.altitude_m, t.velocity_mps);  // (2.20)
  t.heat_flux_wm2 = models::heat_flux(a.rho, a.v_air_norm, model_.vehicle.nose_radius);  // (2.26)
  t.dynamic_pressure_pa = models::dynamic_pressure(a.rho, a.v_air_norm);  // (2.27)
  t.load_factor_g = models::load_factor(a.drag, a.lift);  // (2.28)
  t.density_kgm3 = a.rho;
  t.mach = a.mach;
  return t;
}

msg::ImuSample EnvironmentSimulation::imu() {
  const msg::TruthState t = truth();
  msg::ImuSample m;
  m.tick = tick_;
  m.time_s = t.time_s;
  m.drag_mps2 = t.drag_mps2 + imu_noise_.normal(imu_drag_sigma_);
  m.lift_mps2 = t.lift_mps2 + imu_noise_.normal(imu_lift_sigma_);
  return m;
}

void EnvironmentSimulation::step(double bank_cmd_rad) {
  if (!std::isfinite(bank_cmd_rad)) throw std::invalid_argument("EnvironmentSimulation::step: bank command is not finite");
  bank_cmd_ = bank_cmd_rad;
  // The command is a new right-hand side from here on: restart the integrator (a
  // discontinuity), keeping the state.
  integrator_.reset(time_s(), integrator_.state());
  ++tick_;
  integrator_.advance_to(tick_ * step_s_);
}

}  // namespace gnc::sim
