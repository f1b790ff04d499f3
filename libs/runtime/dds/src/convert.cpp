#include "gnc/dds/convert.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

#include "gnc/msg/fields.hpp"

namespace gnc::dds {
namespace {

// IDL enums are numbered from 0 in the order of gnc::msg's enumerators (idl/*.idl comments).
static_assert(idl::REFERENCE_SOURCE_SENSITIVITY == 1 &&
              static_cast<unsigned>(msg::ReferenceSource::Sensitivity) == 1);
static_assert(idl::NODE_ID_BRIDGE == 4 && static_cast<unsigned>(msg::NodeId::Bridge) == 4);
static_assert(idl::NODE_ID_DRAG_TRACKING == 3 &&
              static_cast<unsigned>(msg::NodeId::DragTracking) == 3);
static_assert(idl::NODE_STATE_FAILED == 4 && static_cast<unsigned>(msg::NodeState::Failed) == 4);
static_assert(idl::NODE_STATE_READY == 1 && static_cast<unsigned>(msg::NodeState::Ready) == 1);
static_assert(idl::RUN_STATUS_FAILED == 1 && static_cast<unsigned>(msg::RunStatus::Failed) == 1);

// One member to IDL: an enum by its number, anything else as it is.
template <class IdlMember, class MsgMember>
void to_member(IdlMember& d, const MsgMember& m) {
  if constexpr (std::is_enum_v<MsgMember>)
    d = static_cast<IdlMember>(static_cast<unsigned>(m));
  else
    d = m;
}

// One member from IDL: an enum's number is checked against the message's enum on the way in.
template <class MsgMember, class IdlMember>
void from_member(MsgMember& m, const IdlMember& d, const char* type, const char* field) {
  if constexpr (std::is_enum_v<MsgMember>) {
    const auto n = static_cast<unsigned>(d);
    const unsigned count = msg::enum_count(MsgMember{});
    if (n >= count)
      throw std::invalid_argument(std::string("gnc::dds::from_idl: ") + type + "." + field + " = " + std::to_string(n) +
                                  " is out of range (0.." + std::to_string(count - 1) + ")");
    m = static_cast<MsgMember>(n);
  } else {
    m = d;
  }
}

}  // namespace

// Both directions from the one field list of each message (gnc/msg/fields.hpp), so that a field
// cannot be converted one way only.
#define GNC_TO(f) to_member(d.f(), m.f);
#define GNC_FROM(f) from_member(m.f, d.f(), type, #f);
#define GNC_CONVERT(T)                        \
  idl::T to_idl(const msg::T& m) {            \
    idl::T d;                                 \
    GNC_MSG_FIELDS_##T(GNC_TO) return d;      \
  }                                           \
  msg::T from_idl(const idl::T& d) {          \
    msg::T m;                                 \
    [[maybe_unused]] const char* type = #T;   \
    GNC_MSG_FIELDS_##T(GNC_FROM) return m;    \
  }
GNC_MSG_MESSAGES(GNC_CONVERT)

}  // namespace gnc::dds
