#include "gnc/dds/convert.hpp"

#include <stdexcept>
#include <string>

namespace gnc::dds {
namespace {

// Field lists shared by both directions, so that a field cannot be converted one way only.
// Enum fields are converted separately (checked on the way in).
// clang-format off
// Tick.tick is Tick.tick_number in IDL (idl/Tick.idl: a member may not be named like its struct).
#define GNC_TICK_FIELDS(X) X(time_s) X(refs_published) X(final)
#define GNC_TRUTH_FIELDS(X)                                                                   \
  X(tick) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad) X(velocity_mps)            \
  X(flight_path_rad) X(heading_rad) X(bank_rad) X(bank_rate_rps) X(bank_cmd_rad) X(mass_kg)   \
  X(drag_mps2) X(lift_mps2) X(energy_jkg) X(heat_flux_wm2) X(dynamic_pressure_pa)             \
  X(load_factor_g) X(density_kgm3) X(mach)
#define GNC_IMU_FIELDS(X) X(tick) X(time_s) X(drag_mps2) X(lift_mps2)
#define GNC_NAV_FIELDS(X)                                                                     \
  X(tick) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad) X(velocity_mps)            \
  X(flight_path_rad) X(heading_rad) X(bank_rad) X(energy_jkg) X(drag_mps2) X(lift_mps2)       \
  X(lift_factor) X(drag_factor) X(mass_factor) X(lift_factor_var) X(drag_factor_var)          \
  X(mass_factor_var)
#define GNC_REF_FIELDS(X)                                                                     \
  X(seq) X(computed_tick) X(valid_from_tick) X(valid) X(reason) X(iterations) X(energy_jkg)   \
  X(drag_mps2) X(lod_vertical) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad)       \
  X(velocity_mps) X(flight_path_rad) X(heading_rad) X(bank_rad)
#define GNC_BANK_FIELDS(X)                                                                    \
  X(tick) X(time_s) X(bank_cmd_rad) X(lod_cmd) X(drag_ref_mps2) X(drag_error_mps2) X(ref_seq) \
  X(reversals)
#define GNC_STATUS_FIELDS(X) X(tick) X(refs_published) X(message)
#define GNC_RESULT_FIELDS(X)                                                                  \
  X(message) X(ticks) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad)                \
  X(velocity_mps) X(dynamic_pressure_pa)

// clang-format on
#define GNC_TO(f) d.f(m.f);
#define GNC_FROM(f) m.f = d.f();

// IDL enums are numbered from 0 in the order of gnc::msg's enumerators (idl/*.idl comments).
template <typename MsgEnum, typename IdlEnum>
MsgEnum checked_enum(IdlEnum v, unsigned count, const char* where) {
  const auto n = static_cast<unsigned>(v);
  if (n >= count) {
    throw std::invalid_argument(std::string("gnc::dds::from_idl: ") + where + " = " +
                                std::to_string(n) + " is out of range (0.." +
                                std::to_string(count - 1) + ")");
  }
  return static_cast<MsgEnum>(n);
}

// The numbering both sides must share (idl/*.idl comments, gnc/msg/messages.hpp).
static_assert(idl::REFERENCE_SOURCE_SENSITIVITY == 1 &&
              static_cast<unsigned>(msg::ReferenceSource::Sensitivity) == 1);
static_assert(idl::NODE_ID_BRIDGE == 4 && static_cast<unsigned>(msg::NodeId::Bridge) == 4);
static_assert(idl::NODE_ID_DRAG_TRACKING == 3 &&
              static_cast<unsigned>(msg::NodeId::DragTracking) == 3);
static_assert(idl::NODE_STATE_FAILED == 4 && static_cast<unsigned>(msg::NodeState::Failed) == 4);
static_assert(idl::NODE_STATE_READY == 1 && static_cast<unsigned>(msg::NodeState::Ready) == 1);
static_assert(idl::RUN_STATUS_FAILED == 1 && static_cast<unsigned>(msg::RunStatus::Failed) == 1);

template <typename IdlEnum, typename MsgEnum>
IdlEnum idl_enum(MsgEnum v) {
  return static_cast<IdlEnum>(static_cast<unsigned>(v));
}

}  // namespace

idl::Tick to_idl(const msg::Tick& m) {
  idl::Tick d;
  d.tick_number(m.tick);
  GNC_TICK_FIELDS(GNC_TO)
  return d;
}
msg::Tick from_idl(const idl::Tick& d) {
  msg::Tick m;
  m.tick = d.tick_number();
  GNC_TICK_FIELDS(GNC_FROM)
  return m;
}

idl::TruthState to_idl(const msg::TruthState& m) {
  idl::TruthState d;
  GNC_TRUTH_FIELDS(GNC_TO)
  return d;
}
msg::TruthState from_idl(const idl::TruthState& d) {
  msg::TruthState m;
  GNC_TRUTH_FIELDS(GNC_FROM)
  return m;
}

idl::ImuSample to_idl(const msg::ImuSample& m) {
  idl::ImuSample d;
  GNC_IMU_FIELDS(GNC_TO)
  return d;
}
msg::ImuSample from_idl(const idl::ImuSample& d) {
  msg::ImuSample m;
  GNC_IMU_FIELDS(GNC_FROM)
  return m;
}

idl::NavEstimate to_idl(const msg::NavEstimate& m) {
  idl::NavEstimate d;
  GNC_NAV_FIELDS(GNC_TO)
  return d;
}
msg::NavEstimate from_idl(const idl::NavEstimate& d) {
  msg::NavEstimate m;
  GNC_NAV_FIELDS(GNC_FROM)
  return m;
}

idl::ReferenceTrajectory to_idl(const msg::ReferenceTrajectory& m) {
  idl::ReferenceTrajectory d;
  GNC_REF_FIELDS(GNC_TO)
  d.source(idl_enum<idl::ReferenceSource>(m.source));
  return d;
}
msg::ReferenceTrajectory from_idl(const idl::ReferenceTrajectory& d) {
  msg::ReferenceTrajectory m;
  GNC_REF_FIELDS(GNC_FROM)
  m.source = checked_enum<msg::ReferenceSource>(d.source(), 2, "ReferenceTrajectory.source");
  return m;
}

idl::BankCommand to_idl(const msg::BankCommand& m) {
  idl::BankCommand d;
  GNC_BANK_FIELDS(GNC_TO)
  return d;
}
msg::BankCommand from_idl(const idl::BankCommand& d) {
  msg::BankCommand m;
  GNC_BANK_FIELDS(GNC_FROM)
  return m;
}

idl::NodeStatus to_idl(const msg::NodeStatus& m) {
  idl::NodeStatus d;
  GNC_STATUS_FIELDS(GNC_TO)
  d.node(idl_enum<idl::NodeId>(m.node));
  d.state(idl_enum<idl::NodeState>(m.state));
  return d;
}
msg::NodeStatus from_idl(const idl::NodeStatus& d) {
  msg::NodeStatus m;
  GNC_STATUS_FIELDS(GNC_FROM)
  m.node = checked_enum<msg::NodeId>(d.node(), 5, "NodeStatus.node");
  m.state = checked_enum<msg::NodeState>(d.state(), 5, "NodeStatus.state");
  return m;
}

idl::RunResult to_idl(const msg::RunResult& m) {
  idl::RunResult d;
  GNC_RESULT_FIELDS(GNC_TO)
  d.status(idl_enum<idl::RunStatus>(m.status));
  return d;
}
msg::RunResult from_idl(const idl::RunResult& d) {
  msg::RunResult m;
  GNC_RESULT_FIELDS(GNC_FROM)
  m.status = checked_enum<msg::RunStatus>(d.status(), 2, "RunResult.status");
  return m;
}

}  // namespace gnc::dds
