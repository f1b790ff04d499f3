// Test harness: time-domain non-rotating flight (gnc_models equations of motion, fixed-step RK4
// at 10 Hz) with a first-order bank lag, flown either at a constant bank (to make a reference)
// or by a DragTracker with perfect navigation.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "gnc/guidance/drag_tracker.hpp"
#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::guidance::testing {

// Nominal table with every density value (and derivative) scaled by a constant factor.
struct ScaledAtmosphere {
  models::AtmosphereTable table;
  double scale = 1.0;
  template <class S>
  models::AtmosphereValue<S> eval(const S& h) const {
    models::AtmosphereValue<S> a = table.eval(h);
    a.rho = scale * a.rho;
    a.drho_dh = scale * a.drho_dh;
    a.d2rho_dh2 = scale * a.d2rho_dh2;
    return a;
  }
};

using TruthModel = models::EntryModel<ScaledAtmosphere, models::PerturbedAero>;

struct Sample {
  double time_s, energy_jkg, altitude_m, velocity_mps, drag_mps2, lod_vertical;
  double longitude_rad, latitude_rad, flight_path_rad, heading_rad, bank_rad, bank_cmd_rad;
  double drag_ref_mps2;  // tracker runs only (D_ref at the energy)
  bool engaged;
  int saturation;
};

struct FlightResult {
  std::vector<Sample> samples;
  int reversals = 0;
};

struct FlightSetup {
  double density_scale = 1.0;
  double cd_scale = 1.0;
  double bank_lag_s = 1.0;       // first-order attitude lag
  double dt_s = 0.1;             // control period and RK4 step
  double final_altitude_m = 10e3;
  double min_velocity_mps = 350.0;
  // Navigation factors as a converged EKF would give them: sensed over model drag and lift.
  bool ideal_factors = true;
  double entry_flight_path_offset_rad = 0.0;  // added to gamma of Table 6.1
  // White navigation noise (seeded, 1 sigma), as the scenario's imu/navigation noise.
  double drag_noise_mps2 = 0.0;
  double altitude_noise_m = 0.0;
  double velocity_noise_mps = 0.0;
  double flight_path_noise_rad = 0.0;
  uint64_t seed = 1;
};

TruthModel truth_model(const FlightSetup& s);
GuidanceModel guidance_model();  // nominal tables, guidance planet, Table 2.1 capsule

// Flies from the entry interface (Table 6.1) with bank_of(nav) commanded every step.
FlightResult fly(const FlightSetup& s, const std::function<double(const msg::NavEstimate&)>& bank_of);

// Flies with a tracker; the samples carry the tracker's D_ref and engagement.
FlightResult fly_tracked(const FlightSetup& s, DragTracker& tracker);

// Constant bank magnitude, sign from the reversal logic towards (lon_t, lat_t) with a fixed
// 3-degree deadband (a reference flight at nominal conditions, or its open-loop replay).
FlightResult fly_constant_bank(const FlightSetup& s, double bank_rad, double lon_t, double lat_t);

// A reference trajectory from a flight (every `stride`-th sample, energy decreasing).
msg::ReferenceTrajectory reference_from(const FlightResult& f, int stride, uint32_t seq);

// Crossrange of (lon, lat) from the great circle through start and target, and the distance
// to the target, on the sphere of radius r_M [m].
double crossrange_m(double lon0, double lat0, double lon_t, double lat_t, double lon, double lat);
double distance_m(double lon_t, double lat_t, double lon, double lat);

}  // namespace gnc::guidance::testing
