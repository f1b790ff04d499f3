#include "closed_loop.hpp"

#include <cmath>

#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/constant_bank.hpp"
#include "gnc/models/energy.hpp"
#include "gnc/models/eom_time.hpp"
#include "gnc/models/rk4.hpp"
#include "gnc/random/random_source.hpp"

namespace gnc::guidance::testing {

using State7 = Eigen::Matrix<double, 7, 1>;  // (h, lon, lat, v, gamma, chi, sigma)

TruthModel truth_model(const FlightSetup& s) {
  models::AeroPerturbation p;
  p.cd_scale = s.cd_scale;
  return TruthModel{models::Planet::guidance(), models::Vehicle{},
                    ScaledAtmosphere{models::make_atmosphere(models::AtmosphereVariant::Nominal),
                                     s.density_scale},
                    models::PerturbedAero(models::AeroTable::representative(), p)};
}

GuidanceModel guidance_model() {
  return GuidanceModel{models::Planet::guidance(), models::Vehicle{},
                       models::make_atmosphere(models::AtmosphereVariant::Nominal),
                       models::AeroTable::representative()};
}

FlightResult fly(const FlightSetup& s, const std::function<double(const msg::NavEstimate&)>& bank_of) {
  const TruthModel m = truth_model(s);
  const GuidanceModel guidance = guidance_model();
  random::RandomSource noise(s.seed);
  FlightResult out;
  State7 x;
  x.head<6>() = models::EntryState{}.vector();
  x[models::kGamma] += s.entry_flight_path_offset_rad;
  x[6] = 0.0;
  double t = 0.0;
  for (uint32_t tick = 0; t < 2000.0; ++tick) {
    const models::StateVector<double> xs = x.head<6>();
    const auto a = models::aero_state(m, xs, models::Vector3<double>(models::Vector3<double>::Zero()));
    msg::NavEstimate nav;
    nav.tick = tick;
    nav.time_s = t;
    nav.altitude_m = xs[models::kH];
    nav.longitude_rad = xs[models::kLon];
    nav.latitude_rad = xs[models::kLat];
    nav.velocity_mps = xs[models::kV];
    nav.flight_path_rad = xs[models::kGamma];
    nav.heading_rad = xs[models::kChi];
    nav.bank_rad = x[6];
    nav.energy_jkg = models::specific_energy(m.planet, xs[models::kH], xs[models::kV]);
    nav.drag_mps2 = a.drag;
    nav.lift_mps2 = a.lift;
    if (s.ideal_factors) {
      const ModelSample ms = model_point(guidance, xs[models::kH], xs[models::kV]);
      nav.drag_factor = a.drag / ms.drag;
      nav.lift_factor = a.lift / (ms.drag * ms.cl / ms.point.cd);
    }
    msg::NavEstimate noisy = nav;
    noisy.drag_mps2 += noise.normal(s.drag_noise_mps2);
    noisy.altitude_m += noise.normal(s.altitude_noise_m);
    noisy.velocity_mps += noise.normal(s.velocity_noise_mps);
    noisy.flight_path_rad += noise.normal(s.flight_path_noise_rad);
    noisy.energy_jkg = models::specific_energy(m.planet, noisy.altitude_m, noisy.velocity_mps);
    const double cmd = bank_of(noisy);
    out.samples.push_back({t, nav.energy_jkg, nav.altitude_m, nav.velocity_mps, a.drag,
                           a.lift / a.drag * std::cos(x[6]), nav.longitude_rad, nav.latitude_rad,
                           nav.flight_path_rad, nav.heading_rad,
                           x[6], cmd, 0.0, false, 0});
    if (xs[models::kH] <= s.final_altitude_m || xs[models::kV] <= s.min_velocity_mps) break;
    const auto f = [&](double, const State7& y) {
      State7 dy;
      dy.head<6>() = models::time_rates(m, models::StateVector<double>(y.head<6>()), y[6]);
      dy[6] = (cmd - y[6]) / s.bank_lag_s;
      return dy;
    };
    x = models::rk4_step(f, t, x, s.dt_s);
    t += s.dt_s;
  }
  return out;
}

FlightResult fly_tracked(const FlightSetup& s, DragTracker& tracker) {
  std::vector<std::pair<double, TrackingTerms>> terms;
  FlightResult out = fly(s, [&](const msg::NavEstimate& nav) {
    const msg::BankCommand c = tracker.step(nav);
    terms.emplace_back(nav.time_s, tracker.last());
    return c.bank_cmd_rad;
  });
  for (size_t i = 0; i < out.samples.size(); ++i) {
    out.samples[i].drag_ref_mps2 = terms[i].second.ref.drag_mps2;
    out.samples[i].engaged = terms[i].second.engaged;
    out.samples[i].saturation = terms[i].second.bank.saturation;
  }
  out.reversals = tracker.reversals();
  return out;
}

FlightResult fly_constant_bank(const FlightSetup& s, double bank_rad, double lon_t, double lat_t) {
  BankSignLogic sign;
  return fly(s, [&](const msg::NavEstimate& nav) {
    const double e = wrap_angle(nav.heading_rad - bearing_to(nav.longitude_rad, nav.latitude_rad, lon_t, lat_t));
    return sign.update(e, 3.0 * models::kDegToRad) * bank_rad;
  });
}

msg::ReferenceTrajectory reference_from(const FlightResult& f, int stride, uint32_t seq) {
  msg::ReferenceTrajectory r;
  r.seq = seq;
  r.valid = true;
  const size_t n = f.samples.size();
  for (size_t i = 0; i < n; i += stride) {
    if (i + stride >= n) i = n - 1;  // always keep the last sample
    const Sample& s = f.samples[i];
    r.energy_jkg.push_back(s.energy_jkg);
    r.drag_mps2.push_back(s.drag_mps2);
    r.lod_vertical.push_back(s.lod_vertical);
    r.time_s.push_back(s.time_s);
    r.altitude_m.push_back(s.altitude_m);
    r.longitude_rad.push_back(s.longitude_rad);
    r.latitude_rad.push_back(s.latitude_rad);
    r.velocity_mps.push_back(s.velocity_mps);
    r.flight_path_rad.push_back(s.flight_path_rad);
    r.heading_rad.push_back(s.heading_rad);
    r.bank_rad.push_back(s.bank_rad);
  }
  return r;
}

double distance_m(double lon_t, double lat_t, double lon, double lat) {
  return models::kMarsRadius * central_angle(lon_t, lat_t, lon, lat);
}

double crossrange_m(double lon0, double lat0, double lon_t, double lat_t, double lon, double lat) {
  const double d = central_angle(lon0, lat0, lon, lat);
  const double b_path = bearing_to(lon0, lat0, lon_t, lat_t);
  const double b_point = bearing_to(lon0, lat0, lon, lat);
  return models::kMarsRadius * std::asin(std::sin(d) * std::sin(b_point - b_path));
}

}  // namespace gnc::guidance::testing
