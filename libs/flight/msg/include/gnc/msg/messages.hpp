// The project's topics as plain C++ values (std only, so that they compile for SPARC).
// idl/ mirrors each struct field by field for DDS; fields.hpp lists each struct's members once
// for everything that goes through them field by field (DDS conversion, replay, the guest wire).
// Units are in the field names; angles are radians unless a name says otherwise.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace gnc::msg {

// Lockstep clock, owned by the environment simulation (docs/architecture.md).
struct Tick {
  uint32_t tick_number = 0;     // 10 Hz step counter, 0 at the entry interface (IDL: a member may not be named like its struct)
  double time_s = 0.0;          // tick_number * step [s]
  uint32_t refs_published = 0;  // reference trajectories the trajectory-update node has published so far
  bool final = false;           // the run ends after this tick
};

// Truth state of the environment simulation at a tick (ground-relative velocity,
// geocentric latitude, spherical altitude: Table 2.3).
struct TruthState {
  uint32_t tick = 0;
  double time_s = 0.0;
  double altitude_m = 0.0;
  double longitude_rad = 0.0;
  double latitude_rad = 0.0;
  double velocity_mps = 0.0;
  double flight_path_rad = 0.0;
  double heading_rad = 0.0;
  double bank_rad = 0.0;       // realised bank angle (attitude loop output)
  double bank_rate_rps = 0.0;
  double bank_cmd_rad = 0.0;   // command being followed during the step that ended here
  double mass_kg = 0.0;
  double drag_mps2 = 0.0;      // drag acceleration magnitude (air-relative)
  double lift_mps2 = 0.0;      // lift acceleration magnitude
  double energy_jkg = 0.0;     // (2.20), ground-relative velocity
  double heat_flux_wm2 = 0.0;  // (2.26)
  double dynamic_pressure_pa = 0.0;  // (2.27), air-relative velocity
  double load_factor_g = 0.0;  // (2.28)
  double density_kgm3 = 0.0;
  double mach = 0.0;
};

// Sensed non-gravitational acceleration (accelerometer), split into drag and lift parts.
struct ImuSample {
  uint32_t tick = 0;
  double time_s = 0.0;
  double drag_mps2 = 0.0;  // measured drag acceleration (noise included)
  double lift_mps2 = 0.0;  // measured lift acceleration magnitude (noise included)
};

// Navigation estimate: state (truth plus white noise) and EKF model-parameter estimates.
struct NavEstimate {
  uint32_t tick = 0;
  double time_s = 0.0;
  double altitude_m = 0.0;
  double longitude_rad = 0.0;
  double latitude_rad = 0.0;
  double velocity_mps = 0.0;
  double flight_path_rad = 0.0;
  double heading_rad = 0.0;
  double bank_rad = 0.0;
  double energy_jkg = 0.0;      // (2.20) of the estimated state
  double drag_mps2 = 0.0;       // sensed drag (IMU)
  double lift_mps2 = 0.0;       // sensed lift (IMU)
  double lift_factor = 1.0;     // EKF estimate of 1 + dL (sensed lift / model lift)
  double drag_factor = 1.0;     // EKF estimate of 1 + dD
  double mass_factor = 1.0;     // EKF estimate of 1 + dm
  double lift_factor_var = 0.0;
  double drag_factor_var = 0.0;
  double mass_factor_var = 0.0;
};

enum class ReferenceSource : uint8_t { Fixed = 0, Sensitivity = 1 };

// Reference trajectory for the drag tracker: drag and vertical lift-over-drag against energy
// (energy decreasing along the arrays), plus the state trajectory it came from.
struct ReferenceTrajectory {
  uint32_t seq = 0;              // 1, 2, ... per trajectory-update node
  uint32_t computed_tick = 0;    // tick of the navigation estimate it was computed from
  uint32_t valid_from_tick = 0;  // first tick at which the tracker may use it (modelled latency)
  bool valid = false;            // false: rejected (e.g. infeasible); the tracker keeps its current one
  ReferenceSource source = ReferenceSource::Fixed;
  std::string reason;            // verdict text (e.g. "converged", "active set changed")
  int32_t iterations = 0;        // corrector iterations (sensitivity mode)
  std::vector<double> energy_jkg;
  std::vector<double> drag_mps2;
  std::vector<double> lod_vertical;  // L/D cos(sigma)
  std::vector<double> time_s;
  std::vector<double> altitude_m;
  std::vector<double> longitude_rad;
  std::vector<double> latitude_rad;
  std::vector<double> velocity_mps;
  std::vector<double> flight_path_rad;
  std::vector<double> heading_rad;
  std::vector<double> bank_rad;
};

// Output of the drag-tracking node for a tick; the environment holds it for the next step.
struct BankCommand {
  uint32_t tick = 0;
  double time_s = 0.0;
  double bank_cmd_rad = 0.0;   // signed bank command
  double lod_cmd = 0.0;        // commanded vertical L/D
  double drag_ref_mps2 = 0.0;  // reference drag at the current energy
  double drag_error_mps2 = 0.0;
  uint32_t ref_seq = 0;        // reference in use
  int32_t reversals = 0;       // bank reversals so far
};

enum class NodeId : uint8_t { Environment = 0, Navigation = 1, TrajectoryUpdate = 2, DragTracking = 3, Bridge = 4 };
enum class NodeState : uint8_t { Starting = 0, Ready = 1, Running = 2, Done = 3, Failed = 4 };

// Heartbeat and lockstep acknowledgement of a node.
struct NodeStatus {
  NodeId node = NodeId::Environment;
  NodeState state = NodeState::Starting;
  uint32_t tick = 0;            // last tick the node has completed
  uint32_t refs_published = 0;  // trajectory-update node: references published so far
  std::string message;
};

enum class RunStatus : uint8_t { Completed = 0, Failed = 1 };

// Published once by the environment when the run ends.
struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;
  uint32_t ticks = 0;
  double time_s = 0.0;
  double altitude_m = 0.0;
  double longitude_rad = 0.0;
  double latitude_rad = 0.0;
  double velocity_mps = 0.0;
  double dynamic_pressure_pa = 0.0;
};

using Message = std::variant<Tick, TruthState, ImuSample, NavEstimate, ReferenceTrajectory,
                             BankCommand, NodeStatus, RunResult>;

// One topic per message type; the index is the variant index.
enum class Topic : uint8_t {
  Tick = 0, TruthState = 1, ImuSample = 2, NavEstimate = 3, ReferenceTrajectory = 4,
  BankCommand = 5, NodeStatus = 6, RunResult = 7
};
inline constexpr int kTopicCount = 8;

inline Topic topic_of(const Message& m) { return static_cast<Topic>(m.index()); }
const char* topic_name(Topic t);  // DDS topic names, e.g. "gnc/tick"
const char* node_name(NodeId n);  // "environment", "navigation", ...

}  // namespace gnc::msg
