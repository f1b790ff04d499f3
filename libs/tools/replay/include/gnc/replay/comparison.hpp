// Recorded against replayed outputs of a node, per topic in publication order (the i-th
// replayed sample of a topic against the i-th recorded one), field by field, exactly (bit for
// bit: the runs are deterministic, so any difference is a change).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::replay {

struct FieldDifference {
  double max_abs = 0.0;      // largest |replayed - recorded| (text fields: 0)
  std::uint64_t samples = 0; // samples in which the field differs
};

struct Comparison {
  std::uint64_t compared = 0;   // sample pairs
  std::uint64_t differing = 0;  // pairs with at least one differing field
  std::uint64_t missing = 0;    // recorded samples the node did not produce
  std::uint64_t extra = 0;      // produced samples the recording does not hold
  std::map<std::string, std::uint64_t> compared_by_topic;
  // "gnc/bank_command.bank_cmd_rad"; vector members aggregated over elements ("...drag_mps2[]").
  std::map<std::string, FieldDifference> fields;
  std::optional<std::int64_t> first_tick;  // tick_group of the first recorded sample that differs or is missing
  std::string first_detail;                 // what differed there
  bool identical() const { return differing == 0 && missing == 0 && extra == 0; }
};

// recorded and replayed: the node's outputs in publication order (any mix of topics).
Comparison compare_outputs(const std::vector<msg::Message>& recorded, const std::vector<msg::Message>& replayed);

// The report `gnc replay --compare` prints.
std::string comparison_text(const Comparison& c);

}  // namespace gnc::replay
