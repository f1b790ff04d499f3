// The messages of the LEON2 guidance link (payloads of frame.hpp, big-endian, bytes.hpp).
// Host = the bridge node (libs/bridge), guest = the guidance program on the LEON2
// (libs/guidance_guest). Sequence: guest Ready; host TrackerSetup, guest SetupAck; then the host
// relays every ReferenceTrajectory as it arrives and one StepRequest per tick, and the guest
// answers each StepRequest with one StepReply. A guest that cannot go on sends Fault.
// decode_* return false when the payload does not have exactly the size its fields imply
// (counted by the receiver as a malformed frame, never acted on).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/guidance/drag_tracker_config.hpp"
#include "gnc/models/constants.hpp"
#include "gnc/models/vehicle.hpp"
#include "gnc/msg/messages.hpp"

namespace gnc::wire {

constexpr std::uint32_t kProtocolVersion = 1;

enum class MsgType : std::uint8_t {
  Ready = 0x01,      // guest -> host
  Setup = 0x10,      // host -> guest
  SetupAck = 0x11,   // guest -> host
  Reference = 0x20,  // host -> guest
  StepRequest = 0x30,  // host -> guest
  StepReply = 0x31,    // guest -> host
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

bool decode(const std::vector<std::uint8_t>& p, Ready& m);
bool decode(const std::vector<std::uint8_t>& p, TrackerSetup& m);
bool decode(const std::vector<std::uint8_t>& p, SetupAck& m);
bool decode(const std::vector<std::uint8_t>& p, msg::ReferenceTrajectory& m);
bool decode(const std::vector<std::uint8_t>& p, StepRequest& m);
bool decode(const std::vector<std::uint8_t>& p, StepReply& m);
bool decode(const std::vector<std::uint8_t>& p, Fault& m);

// A whole frame of one message (frame.hpp).
template <class M>
std::vector<std::uint8_t> frame_of(MsgType t, const M& m);

}  // namespace gnc::wire
