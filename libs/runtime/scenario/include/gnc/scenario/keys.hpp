// The scenario keys as docs/scenario.md's key tables list them, derived from the one description
// of the keys (libs/runtime/scenario/src/fields.hpp); tests/runtime/scenario compares the two.
#pragma once

#include <string>
#include <vector>

namespace gnc::scenario {

struct KeyRow {
  std::string key;            // dotted path, e.g. "guidance.trajectory_update.period_s"
  std::string unit;           // "m", "deg", "" when none
  std::string default_value;  // e.g. "120000", "`builtin`", "true"
  std::string range;          // e.g. "(0, 200000]", "`nominal`, `cold_clear`, `warm_dusty`"
};

// Every key in file order (the order dump_scenario writes them in).
std::vector<KeyRow> key_table();

}  // namespace gnc::scenario
