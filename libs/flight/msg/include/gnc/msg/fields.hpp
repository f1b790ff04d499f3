// Each message's fields, written once: the names and order of the members of messages.hpp,
// which are those of idl/*.idl (the IDL stays the source of truth for DDS; test
// tests/flight/msg/idl_fields_test.cpp fails when the two disagree).
//
// GNC_MSG_FIELDS_<Message>(X) expands X(member) for every member, in order. Written over it:
//   - visit_fields(m, v): v(name, member) for every member of a message (const or not);
//   - the DDS conversion (libs/runtime/dds/src/convert.cpp: X(f) is d.f(m.f) and back);
//   - replay's field names and comparison (libs/tools/replay/src/message_fields.cpp);
//   - the guest wire format of NavEstimate, BankCommand and ReferenceTrajectory
//     (libs/flight/wire/src/guest_messages.cpp: each member by its type).
#pragma once

#include <type_traits>

#include "gnc/msg/messages.hpp"

// clang-format off
#define GNC_MSG_FIELDS_Tick(X) X(tick_number) X(time_s) X(refs_published) X(final)
#define GNC_MSG_FIELDS_TruthState(X)                                                          \
  X(tick) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad) X(velocity_mps)            \
  X(flight_path_rad) X(heading_rad) X(bank_rad) X(bank_rate_rps) X(bank_cmd_rad) X(mass_kg)   \
  X(drag_mps2) X(lift_mps2) X(energy_jkg) X(heat_flux_wm2) X(dynamic_pressure_pa)             \
  X(load_factor_g) X(density_kgm3) X(mach)
#define GNC_MSG_FIELDS_ImuSample(X) X(tick) X(time_s) X(drag_mps2) X(lift_mps2)
#define GNC_MSG_FIELDS_NavEstimate(X)                                                         \
  X(tick) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad) X(velocity_mps)            \
  X(flight_path_rad) X(heading_rad) X(bank_rad) X(energy_jkg) X(drag_mps2) X(lift_mps2)       \
  X(lift_factor) X(drag_factor) X(mass_factor) X(lift_factor_var) X(drag_factor_var)          \
  X(mass_factor_var)
#define GNC_MSG_FIELDS_ReferenceTrajectory(X)                                                 \
  X(seq) X(computed_tick) X(valid_from_tick) X(valid) X(source) X(reason) X(iterations)       \
  X(energy_jkg) X(drag_mps2) X(lod_vertical) X(time_s) X(altitude_m) X(longitude_rad)         \
  X(latitude_rad) X(velocity_mps) X(flight_path_rad) X(heading_rad) X(bank_rad)
#define GNC_MSG_FIELDS_BankCommand(X)                                                         \
  X(tick) X(time_s) X(bank_cmd_rad) X(lod_cmd) X(drag_ref_mps2) X(drag_error_mps2) X(ref_seq) \
  X(reversals)
#define GNC_MSG_FIELDS_NodeStatus(X) X(node) X(state) X(tick) X(refs_published) X(message)
#define GNC_MSG_FIELDS_RunResult(X)                                                           \
  X(status) X(message) X(ticks) X(time_s) X(altitude_m) X(longitude_rad) X(latitude_rad)      \
  X(velocity_mps) X(dynamic_pressure_pa)
// Every message, as M(Message).
#define GNC_MSG_MESSAGES(M) \
  M(Tick) M(TruthState) M(ImuSample) M(NavEstimate) M(ReferenceTrajectory) M(BankCommand) M(NodeStatus) M(RunResult)
// clang-format on

namespace gnc::msg {

// The number of values of each enum of the messages (the IDL enums have the same, numbered alike).
constexpr unsigned enum_count(ReferenceSource) { return 2; }
constexpr unsigned enum_count(NodeId) { return 5; }
constexpr unsigned enum_count(NodeState) { return 5; }
constexpr unsigned enum_count(RunStatus) { return 2; }

#define GNC_MSG_VISIT_FIELD(f) v(#f, m.f);
#define GNC_MSG_VISIT(T)                                                        \
  template <class M, class V>                                                   \
  std::enable_if_t<std::is_same_v<std::remove_const_t<M>, T>> visit_fields(M& m, V&& v) { \
    GNC_MSG_FIELDS_##T(GNC_MSG_VISIT_FIELD)                                     \
  }
GNC_MSG_MESSAGES(GNC_MSG_VISIT)
#undef GNC_MSG_VISIT
#undef GNC_MSG_VISIT_FIELD

}  // namespace gnc::msg
