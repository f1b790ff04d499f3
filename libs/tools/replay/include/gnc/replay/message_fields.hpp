// Field-by-field view of a topic value, for comparisons: every member as a number (integers,
// enums and booleans exactly representable), strings as text, vector members one entry per
// element ("drag_mps2[3]") plus their length ("drag_mps2.size").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::replay {

struct Field {
  std::string name;
  double number = 0.0;
  std::string text;
  bool is_text = false;
};

std::vector<Field> fields_of(const msg::Message& m);

// The lockstep tick a message belongs to, for replay pacing and reports: the tick member of
// Tick, TruthState, ImuSample, NavEstimate, BankCommand and of a NodeStatus that acknowledges a
// tick; computed_tick of a ReferenceTrajectory. Start-up statuses (Starting, Ready) come before
// tick 0 (kStartGroup), the RunResult after every tick (kEndGroup).
inline constexpr std::int64_t kStartGroup = -1;
inline constexpr std::int64_t kEndGroup = INT64_MAX;
std::int64_t tick_group(const msg::Message& m);

}  // namespace gnc::replay
