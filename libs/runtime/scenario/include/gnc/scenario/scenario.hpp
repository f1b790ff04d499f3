// A run described by a scenario YAML (docs/scenario.md): plain structs whose member initialisers
// are the defaults. SI units as the field names say; angles in degrees where the name says _deg.
// Each section's keys, units and allowed ranges are described once, in libs/runtime/scenario/src/fields.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gnc::scenario {

// Entry interface point, Table 6.1 (EIP).
struct Entry {
  double altitude_m = 120000.0;
  double longitude_deg = 0.0;
  double latitude_deg = 25.0;
  double velocity_mps = 5440.8;
  double flight_path_deg = -14.5;
  double heading_deg = 97.4;
};

// Parachute opening target, Table 6.1 (POC) and the 430 m/s terminal-velocity target.
struct Target {
  double altitude_m = 10000.0;
  double longitude_deg = 11.3;
  double latitude_deg = 23.3;
  double velocity_mps = 430.0;
  // Parachute dynamic-pressure limit at opening; unset: the thesis's critical velocity turned
  // into a dynamic pressure on the nominal atmosphere (derived.hpp: max_dynamic_pressure_pa).
  std::optional<double> max_dynamic_pressure_pa;
};

// The run ends at the first tick whose estimated energy is at or below the stop energy
// (derived.hpp: stop_energy_jkg), or below altitude_floor_m, or after max_time_s.
struct Stop {
  std::optional<double> energy_jkg;  // unset: E(target.altitude_m, target.velocity_mps) by (2.20)
  double altitude_floor_m = 5000.0;
  double max_time_s = 2000.0;
};

struct Planet {
  bool rotation = true;  // Omega_M of Table 2.2 in the truth dynamics
  bool j2 = true;        // J2 = 1.96045e-3 in the truth gravity
};

// Table 2.1.
struct Vehicle {
  double mass_kg = 1050.0;
  double reference_area_m2 = 6.1575;
  double nose_radius_m = 0.7;
};

enum class AtmosphereVariant { Nominal, ColdClear, WarmDusty };

// Density factor 1 + a(h) sin(2 pi h / wavelength + phase); a is interpolated linearly in
// altitude from amplitude_entry (at entry.altitude_m) to amplitude_chute (at target.altitude_m).
struct DensitySine {
  double amplitude_entry = 0.0;
  double amplitude_chute = 0.0;
  double wavelength_m = 20000.0;
  double phase_deg = 0.0;
};

struct Atmosphere {
  std::string table = "builtin";  // "builtin" or an absolute CSV path (resolved at load)
  AtmosphereVariant variant = AtmosphereVariant::Nominal;
  double blend = 0.0;  // effective blend: -1 cold-clear, 0 nominal, +1 warm-dusty
  DensitySine density_sine;
};

enum class WindModel { None, Constant, Table, Sine };

// Sinusoidal wind along one horizontal direction (thesis Section 6.5.1, Figure 6.15, Table 6.4):
// w(h) = a(h) sin(2 pi h / wavelength + phase) (cos direction, sin direction) in (north, east),
// a(h) linear in altitude from amplitude_entry_mps (at entry.altitude_m) to amplitude_chute_mps
// (at target.altitude_m), held outside; direction is where the air moves to, from north.
struct WindSine {
  double amplitude_entry_mps = 0.0;
  double amplitude_chute_mps = 0.0;
  double wavelength_m = 20000.0;
  double phase_deg = 0.0;
  double direction_deg = 0.0;
};

struct Wind {
  WindModel model = WindModel::None;
  double north_mps = 0.0;  // constant model only
  double east_mps = 0.0;   // constant model only
  std::string table;       // table model only: absolute CSV path (altitude_m, north_mps, east_mps)
  WindSine sine;           // sine model only
};

// Coefficient factor 1 + amplitude sin(2 pi M / wavelength_mach + phase).
struct MachSine {
  double amplitude = 0.0;
  double wavelength_mach = 5.0;
  double phase_deg = 0.0;
};

struct Aerodynamics {
  std::string table = "builtin";  // "builtin" or an absolute CSV path (mach, cd, cl)
  double cd_scale = 1.0;
  double cl_scale = 1.0;
  MachSine cd_sine;
  MachSine cl_sine;
};

// Offsets added to the entry state and the vehicle mass.
struct Perturbations {
  double altitude_m = 0.0;
  double longitude_deg = 0.0;
  double latitude_deg = 0.0;
  double velocity_mps = 0.0;
  double flight_path_deg = 0.0;
  double heading_deg = 0.0;
  double mass_kg = 0.0;
};

// 1-sigma white noise on the sensed accelerations.
struct Imu {
  double drag_noise_mps2 = 0.0;
  double lift_noise_mps2 = 0.0;
};

struct Ekf {
  bool enabled = true;
  double process_noise = 1e-6;
  double measurement_noise_mps2 = 0.01;
  double initial_variance = 0.01;
};

// 1-sigma white noise added to the truth state by the navigation node.
struct Navigation {
  double altitude_noise_m = 0.0;
  double position_noise_deg = 0.0;  // longitude and latitude
  double velocity_noise_mps = 0.0;
  double angle_noise_deg = 0.0;     // flight-path and heading angles
  Ekf ekf;
};

// Which way the bank loop rolls to a command of the other sign: through lift-up (|sigma| passes 0,
// never 180 deg) or the shortest way (through 180 deg when |sigma| > 90 deg).
enum class ReversalPath { LiftUp, Shortest };

// Bank-angle loop (gnc/guidance/attitude_loop.hpp): rate demand from kp e + ki int(e), bank
// acceleration kd (rate demand - rate), both smoothly limited.
struct Attitude {
  double kp = 1.0;  // 1/s
  double ki = 0.0;  // 1/s^2
  double kd = 4.0;  // 1/s
  double max_rate_deg_s = 15.0;
  double max_accel_deg_s2 = 5.0;
  double initial_bank_deg = 0.0;
  ReversalPath reversal = ReversalPath::LiftUp;
};

enum class GuidanceTarget { Native, Leon2Qemu };
enum class UpdateMode { Fixed, OpenLoop, Sensitivity, PredictorCorrector };

// Mode fixed: which fixed reference is tracked.
enum class FixedReference { Design, Catalog };

// The planet model the sensitivity catalog is prepared on and Theta's G(z, p) uses on board
// (entry/planet_model.hpp): the thesis's non-rotating planet with central gravity (Problem
// 6.15), the rotating planet with central gravity, or the rotating planet with J2.
enum class CatalogPlanet { NonRotating, Rotating, RotatingJ2 };

// Asynchronous operation (Section 6.4): on an update slot the trajectory is recomputed only
// when the estimated position is farther than position_error_km from the tracked trajectory
// at the same energy, or when the drag error accumulated since it was accepted,
// |int (D - D_ref) dE| / int D_ref dE, exceeds drag_error_fraction (docs/two_dof.md).
struct Asynchronous {
  bool enabled = false;
  double position_error_km = 2.0;
  double drag_error_fraction = 0.02;
};

// Mode sensitivity: the online update's choices beyond Algorithm 3 (docs/two_dof.md,
// "Decisions"; trajectory_update::OnlineUpdateOptions). All false flies Theta as the thesis states it.
struct SensitivityUpdate {
  bool keep_reference_crossrange = true;  // Theta corrects range only, the tracker cross-range
  bool activate_bounds = true;            // v_f <= 450 m/s may become active in the corrector
  bool partial_steps = true;              // a rejected step retried part of the way, re-anchored
  // A rejected update is replaced by the plan of the numeric predictor-corrector (its keys
  // below), re-planned on every update Theta computes (docs/two_dof.md, "Predictor-corrector fallback").
  bool predictor_corrector_fallback = false;
};

// Mode predictor_corrector (Section 3.2.2, docs/predictor_corrector.md): on every update slot
// the bank profile, linear in energy from the current to the stop energy, is re-solved on the
// on-board model so that the predicted flight reaches the target.
struct PredictorCorrector {
  double step_s = 1.0;          // RK4 step of the predictor
  uint64_t max_iterations = 6;  // Levenberg-Marquardt iterations per update
  double tolerance_km = 0.05;   // stop when the residual (downrange, altitude) is below
  double factor_gain = 0.1;     // fading-memory gain per update on the EKF ratios kD/km, kL/km (1: no memory)
  double altitude_weight = 1.0; // weight of the altitude residual against the downrange one (both km)
  double ratio_height_m = 5000.0;   // the ratios' deviation from 1 decays as exp(-(h0 - h) / this) below h0
};

struct TrajectoryUpdate {
  UpdateMode mode = UpdateMode::Fixed;
  double period_s = 10.0;
  double latency_s = 0.1;
  // Sensitivity catalog (gnc prepare): "auto" (prepared on first use and cached, docs/two_dof.md)
  // or an absolute path (resolved at load against the scenario's folder).
  std::string catalog = "auto";
  CatalogPlanet catalog_planet = CatalogPlanet::NonRotating;  // the catalog's and the on-board model's planet
  FixedReference fixed_reference = FixedReference::Design;  // mode fixed only
  Asynchronous asynchronous;                                // mode sensitivity only
  SensitivityUpdate sensitivity;                            // mode sensitivity only
  PredictorCorrector predictor_corrector;                   // mode predictor_corrector only
};

struct BankPoint {
  double time_s = 0.0;
  double bank_deg = 0.0;
};

// Open-loop bank: constant_bank_deg if schedule is empty, else the schedule interpolated
// linearly in time and held beyond its ends (derived.hpp: open_loop_bank_deg).
struct OpenLoop {
  double constant_bank_deg = 0.0;
  std::vector<BankPoint> schedule;
};

// The drag tracker's parameters (docs/drag_tracking.md, gnc::guidance::DragTrackerConfig); a
// parameter not given keeps the tracker's default (gnc::nodes::make_tracker_config).
struct TrackingParameters {
  std::optional<double> omega_per_jkg;
  std::optional<double> damping;
  std::optional<double> integral_pole_ratio;
  std::optional<bool> relative_error;
  std::optional<double> feedback_limit;
  std::optional<double> max_time_frequency_rad_s;
  std::optional<double> bank_min_deg;
  std::optional<double> bank_max_deg;
  std::optional<double> engage_drag_mps2;
  std::optional<double> blend_full_fraction;
  std::optional<double> blend_start_fraction;
  std::optional<double> deadband_high_deg;
  std::optional<double> deadband_low_deg;
  std::optional<double> deadband_velocity_high_mps;
  std::optional<double> deadband_velocity_low_mps;
};

struct Tracking {
  double rate_hz = 10.0;
  // false: the drag feedback never engages and the tracker flies the reference's vertical L/D
  // u_ref(E) with its bank law and reversal logic (the plan flown directly, predictor_corrector).
  bool drag_feedback = true;
  TrackingParameters parameters;
};

// target leon2-qemu: what the bridge does when the LEON2 guest stops answering (docs/leon2.md):
// end_run ends the run with a message naming the tick; keep_last_trajectory goes on tracking on
// the host with the last valid trajectory (no further updates).
enum class GuestLoss { EndRun, KeepLastTrajectory };
struct Leon2 {
  GuestLoss on_guest_loss = GuestLoss::EndRun;
};

// A node role a process of the user's own plays in a distributed launch (docs/topics.md, "Writing
// your own node"): the launcher starts the other nodes and waits for it.
enum class ExternalRole { TrajectoryUpdate, DragTracking };

struct Guidance {
  GuidanceTarget target = GuidanceTarget::Native;
  std::vector<ExternalRole> external;  // guidance.external: roles played by the user's processes
  Leon2 leon2;
  TrajectoryUpdate trajectory_update;
  OpenLoop open_loop;
  Tracking tracking;
};

struct Simulation {
  double rate_hz = 10.0;  // lockstep step = 1 / rate_hz
  double rtol = 1e-12;  // CVODE relative tolerance (docs/simulation.md: converged)
  double atol = 1e-10;  // absolute tolerance, scaled per state (docs/simulation.md)
  double realtime_factor = 0.0;  // simulated s per wall-clock s; 0 = as fast as possible
};

// DDS-Security of a distributed run (docs/security.md): a keystore made for the launch and
// removed at its end, a lasting keystore folder (gnc security init), or none.
enum class SecurityMode { Ephemeral, Keystore, Off };

// transport.security: ephemeral | off | a keystore folder (YAML: the path itself).
struct Security {
  SecurityMode mode = SecurityMode::Ephemeral;
  std::string keystore;  // mode Keystore: the folder, absolute
  bool operator==(const Security& o) const { return mode == o.mode && keystore == o.keystore; }
};

struct Transport {
  std::optional<uint32_t> domain_id;  // unset = "auto" (the launcher picks a free one)
  std::vector<std::string> interfaces;  // IPv4; empty = loopback only
  std::vector<std::string> peers;       // IPv4
  double timeout_s = 30.0;
  Security security;
};

struct Output {
  std::string dir;     // default "out/<name>" (set at load); relative to the working directory
  std::string record;  // empty = no recording; a relative path is relative to dir
};

struct Scenario {
  std::string name;  // default: the scenario file's stem
  uint64_t seed = 1;
  Entry entry;
  Target target;
  Stop stop;
  Planet planet;
  Vehicle vehicle;
  Atmosphere atmosphere;
  Wind wind;
  Aerodynamics aerodynamics;
  Perturbations perturbations;
  Imu imu;
  Navigation navigation;
  Attitude attitude;
  Guidance guidance;
  Simulation simulation;
  Transport transport;
  Output output;
};

// Field-by-field equality (doubles compared exactly).
bool operator==(const Scenario& a, const Scenario& b);
inline bool operator!=(const Scenario& a, const Scenario& b) { return !(a == b); }

// YAML spellings of the enumerations ("cold_clear", "leon2-qemu", ...).
const char* to_string(AtmosphereVariant v);
const char* to_string(WindModel m);
const char* to_string(GuidanceTarget t);
const char* to_string(GuestLoss l);
const char* to_string(SecurityMode m);  // "ephemeral", "keystore", "off"
const char* to_string(UpdateMode m);
const char* to_string(ExternalRole r);  // "trajectory_update", "drag_tracking" (the node names)
// Adds the role named `name` to s.guidance.external (once); throws std::invalid_argument naming
// the roles there are when there is no such role.
void add_external_role(Scenario& s, const std::string& name);
const char* to_string(FixedReference r);
const char* to_string(CatalogPlanet p);
const char* to_string(ReversalPath r);

}  // namespace gnc::scenario
