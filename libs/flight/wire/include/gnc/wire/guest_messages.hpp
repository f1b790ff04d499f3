// The messages of the LEON2 guidance link (payloads of frame.hpp, big-endian, bytes.hpp).
// Host = the bridge node (libs/runtime/bridge), guest = the guidance program on the LEON2
// (libs/flight/guest). Sequence: guest Ready; host TrackerSetup, guest SetupAck; then the host
// relays every ReferenceTrajectory as it arrives and one StepRequest per tick, and the guest
// answers each StepRequest with one StepReply. A guest that cannot go on sends Fault.
// With the online update on the guest (trajectory-update mode sensitivity): after SetupAck the
// host sends UpdateSetup and, for a catalog over the link, CatalogChunk frames holding the
// catalog file's bytes in order; the guest answers UpdateAck and then the UpdateReply of the
// catalog's nominal (seq 1). On every update tick the host sends UpdateRequest before that
// tick's StepRequest and the guest answers UpdateReply (the whole ReferenceTrajectory, valid or
// rejected, with seq, computed_tick and valid_from_tick set as the trajectory-update node sets
// them); the guest's tracker takes the reference at once (it is never sent back).
// With the predictor-corrector on the guest (trajectory-update mode predictor_corrector, role
// Planner; or the hybrid's fallback, role Fallback, after the UpdateAck of UpdateSetup): the host
// sends PredictorSetup and the guest answers UpdateAck, then for the Planner the UpdateReply of
// the plan from the nominal entry (seq 1). On an update tick the Planner answers UpdateRequest
// with its plan; with the Fallback the guest answers Theta's reference and, when Theta
// rejected, a second UpdateReply with the fallback's plan (the fallback re-plans on every
// update, as the native node's).
// DropReference (real-time mode: the reply missed its slot) makes the guest's tracker treat
// that reference as rejected.
// decode_* return false when the payload does not have exactly the size its fields imply
// (counted by the receiver as a malformed frame, never acted on).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/guidance/attitude_loop.hpp"
#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/models/constants.hpp"
#include "gnc/models/vehicle.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::wire {

constexpr std::uint32_t kProtocolVersion = 4;

enum class MsgType : std::uint8_t {
  Ready = 0x01,      // guest -> host
  Setup = 0x10,      // host -> guest
  SetupAck = 0x11,   // guest -> host
  Reference = 0x20,  // host -> guest
  StepRequest = 0x30,  // host -> guest
  StepReply = 0x31,    // guest -> host
  UpdateSetup = 0x40,    // host -> guest
  CatalogChunk = 0x41,   // host -> guest (payload: the next bytes of the catalog file)
  UpdateAck = 0x42,      // guest -> host
  UpdateRequest = 0x43,  // host -> guest
  UpdateReply = 0x44,    // guest -> host
  DropReference = 0x45,  // host -> guest
  PredictorSetup = 0x46,  // host -> guest (answered by UpdateAck)
  Fault = 0x7F,        // guest -> host
};

struct Ready {
  std::uint32_t protocol = kProtocolVersion;
  std::uint32_t heap_bytes = 0;  // guest heap in use at start
};

// Everything the guest's drag tracker needs that the host derives from the scenario: the
// tracker configuration and the on-board model (planet, vehicle, atmosphere and aerodynamic
// tables as samples: the guest fits the same splines).
struct TrackerSetup {
  guidance::DragTrackerConfig config;
  models::Planet planet;
  models::Vehicle vehicle;
  std::vector<double> altitude_m, density_kgm3, sound_speed_mps;
  std::vector<double> mach, cd, cl;
  std::uint32_t every_ticks = 1;  // tracking period in ticks (command held in between)
};

enum class SetupStatus : std::uint8_t { Ok = 0, Malformed = 1, BadAtmosphere = 2, BadAero = 3, BadConfig = 4 };
const char* setup_status_text(SetupStatus s);

struct SetupAck {
  SetupStatus status = SetupStatus::Ok;
  std::uint32_t heap_bytes = 0;  // guest heap in use after the set-up
};

struct StepRequest {
  std::uint32_t tick = 0;
  double time_s = 0.0;
  std::uint32_t refs_published = 0;
  msg::NavEstimate nav;
};

// Link health as the guest sees it (its decoder's counts plus payloads it refused).
struct GuestCounts {
  std::uint32_t frames = 0, bad_crc = 0, bad_length = 0, malformed = 0;
  std::uint32_t heap_bytes = 0;  // guest heap in use (high-water mark of sbrk)
};

struct StepReply {
  msg::BankCommand command;
  GuestCounts counts;
};

// The online update's set-up: the entry problem's parameters that the host derives from the
// scenario (the on-board model is the TrackerSetup's, on the planet model named here: the entry
// problem uses the same guidance model, nodes::make_entry_problem), the update slots, and where
// the catalog is.
enum class CatalogSource : std::uint8_t {
  Link = 0,    // catalog_bytes follow in CatalogChunk frames (user mode: the pipe)
  Memory = 1,  // already in guest memory at catalog_address (bare metal: QEMU's loader device)
};

struct UpdateSetup {
  double target_velocity_mps = 0.0;              // v_target of (6.16a)
  double target_altitude_m = 0.0;                // the terminal target of p (6.12a)
  double target_longitude_rad = 0.0, target_latitude_rad = 0.0;
  double nominal_mass_kg = 0.0;                  // m0 of dm = (km - 1) m0
  std::uint32_t period_ticks = 0;                // an update on every tick k = n period_ticks, n >= 1
  std::uint32_t latency_ticks = 0;               // valid_from_tick = k + latency_ticks
  CatalogSource catalog_source = CatalogSource::Link;
  std::uint32_t catalog_address = 0;             // Memory: guest address of the file's first byte
  std::uint32_t catalog_bytes = 0;               // size of the catalog file
  std::vector<double> p0;                        // the scenario's nominal parameter (6.12a): the
                                                 // catalog's first reference must have been solved at it
  // trajectory_update::OnlineUpdateOptions (scenario guidance.trajectory_update.sensitivity).
  bool keep_reference_crossrange = true, activate_bounds = true, partial_steps = true;
  // The entry problem's planet (nodes::catalog_planet): rotation and J2 of models::Planet, the
  // TrackerSetup's constants; both false is the thesis's non-rotating model.
  bool planet_rotation = false, planet_j2 = false;
};

// The predictor-corrector's set-up (trajectory_update::PredictorConfig and
// PredictorCorrectorOptions as nodes::predictor_config and nodes::predictor_corrector_options
// derive them from the scenario) less what the TrackerSetup carries: the on-board model's
// tables, vehicle and planet constants, and the lateral configuration (the tracker's).
enum class PredictorRole : std::uint8_t {
  Planner = 0,   // trajectory-update mode predictor_corrector: the plan is the update
  Fallback = 1,  // the hybrid: flown when Theta rejects (after UpdateSetup)
};

struct PredictorSetup {
  PredictorRole role = PredictorRole::Planner;
  bool planet_rotation = true, planet_j2 = true;  // the predictor's planet: the scenario's truth flags
  double stop_energy_jkg = 0.0;                   // J/kg, E_f
  double step_s = 0.0;                            // s, the predictor's RK4 step
  double ratio_height_m = 0.0;                    // m, H of the EKF ratios' decay
  guidance::AttitudeLoopConfig attitude;          // the bank loop the predictor flies
  double entry_longitude_rad = 0.0, entry_latitude_rad = 0.0;    // rad, the downrange origin
  double target_longitude_rad = 0.0, target_latitude_rad = 0.0;  // rad
  double target_altitude_m = 0.0;                 // m
  double max_time_s = 0.0, altitude_floor_m = 0.0;  // s, m: where a prediction also ends
  // The unperturbed entry (time 0, factors 1): m, rad, rad, m/s, rad, rad, rad.
  double nominal_altitude_m = 0.0, nominal_longitude_rad = 0.0, nominal_latitude_rad = 0.0;
  double nominal_velocity_mps = 0.0, nominal_flight_path_rad = 0.0, nominal_heading_rad = 0.0;
  double nominal_bank_rad = 0.0;
  double factor_gain = 0.0;                       // fading-memory gain on the EKF ratios
  std::uint32_t max_iterations = 0;               // Levenberg-Marquardt iterations per update
  double tolerance_km = 0.0;                      // km
  double altitude_weight = 0.0;                   // of the altitude residual
  std::uint32_t period_ticks = 0;                 // Planner: an update on every tick k = n period_ticks
  std::uint32_t latency_ticks = 0;                // Planner: valid_from_tick = k + latency_ticks
};

// The entry problem's planet on the guest: the TrackerSetup's planet (tracker_planet) with the
// UpdateSetup's rotation and J2 (nodes::catalog_planet on the host).
models::Planet entry_problem_planet(const models::Planet& tracker_planet, const UpdateSetup& u);

enum class UpdateStatus : std::uint8_t {
  Ok = 0, Malformed = 1, NoTracker = 2, BadCatalog = 3, WrongProblem = 4, BadSetup = 5
};
const char* update_status_text(UpdateStatus s);

struct UpdateAck {
  UpdateStatus status = UpdateStatus::Ok;
  std::uint32_t heap_bytes = 0;   // guest heap in use after decoding the catalog
  std::uint32_t references = 0;   // references in the decoded catalog
  std::string text;               // what went wrong (empty when Ok)
};

struct UpdateRequest {
  std::uint32_t tick = 0;
  msg::NavEstimate nav;
};

struct UpdateReply {
  msg::ReferenceTrajectory reference;  // every field (encode_full)
  GuestCounts counts;
};

struct DropReference {
  std::uint32_t seq = 0;
};

struct Fault {
  std::uint8_t code = 0;
  std::string text;
};

std::vector<std::uint8_t> encode(const Ready& m);
std::vector<std::uint8_t> encode(const TrackerSetup& m);
std::vector<std::uint8_t> encode(const SetupAck& m);
std::vector<std::uint8_t> encode(const msg::ReferenceTrajectory& m);  // the fields the tracker uses
std::vector<std::uint8_t> encode(const StepRequest& m);
std::vector<std::uint8_t> encode(const StepReply& m);
std::vector<std::uint8_t> encode(const Fault& m);
std::vector<std::uint8_t> encode(const UpdateSetup& m);
std::vector<std::uint8_t> encode(const UpdateAck& m);
std::vector<std::uint8_t> encode(const UpdateRequest& m);
std::vector<std::uint8_t> encode(const UpdateReply& m);
std::vector<std::uint8_t> encode(const DropReference& m);
std::vector<std::uint8_t> encode(const PredictorSetup& m);

bool decode(const std::vector<std::uint8_t>& p, Ready& m);
bool decode(const std::vector<std::uint8_t>& p, TrackerSetup& m);
bool decode(const std::vector<std::uint8_t>& p, SetupAck& m);
bool decode(const std::vector<std::uint8_t>& p, msg::ReferenceTrajectory& m);
bool decode(const std::vector<std::uint8_t>& p, StepRequest& m);
bool decode(const std::vector<std::uint8_t>& p, StepReply& m);
bool decode(const std::vector<std::uint8_t>& p, Fault& m);
bool decode(const std::vector<std::uint8_t>& p, UpdateSetup& m);
bool decode(const std::vector<std::uint8_t>& p, UpdateAck& m);
bool decode(const std::vector<std::uint8_t>& p, UpdateRequest& m);
bool decode(const std::vector<std::uint8_t>& p, UpdateReply& m);
bool decode(const std::vector<std::uint8_t>& p, DropReference& m);
bool decode(const std::vector<std::uint8_t>& p, PredictorSetup& m);

// A whole frame of one message (frame.hpp).
template <class M>
std::vector<std::uint8_t> frame_of(MsgType t, const M& m);

}  // namespace gnc::wire
