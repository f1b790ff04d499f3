#include "gnc/nodes/update_verdict.hpp"

#include <cstdio>
#include <cstdlib>

namespace gnc::nodes {

namespace {

constexpr const char* kTauTag = trajectory_update::kVerdictTauTag;

std::size_t length(const char* s) { return std::char_traits<char>::length(s); }

}  // namespace

// "OUTCOME (tau X)" -> outcome, tau; anything else -> the whole text, tau -1.
Verdict parse_verdict(const std::string& text) {
  Verdict v;
  v.outcome = text;
  const std::string::size_type at = text.rfind(kTauTag);
  if (at == std::string::npos || text.back() != ')') return v;
  const std::string num = text.substr(at + length(kTauTag));
  char* end = nullptr;
  const double tau = std::strtod(num.c_str(), &end);
  if (end == num.c_str() || *end != ')' || end[1] != '\0') return v;
  v.outcome = text.substr(0, at);
  v.tau = tau;
  return v;
}

void UpdateStats::add(const Verdict& v, bool valid, unsigned computed_tick) {
  ++outcomes[v.outcome];
  if (valid) {
    ++accepted;
    tau_last_accepted = v.tau;
    tick_last_accepted = computed_tick;
  } else {
    ++rejected;
  }
  tau_last = v.tau;
}

}  // namespace gnc::nodes
