#include "gnc/trajectory_update/update_verdict.hpp"

#include <cstdio>
#include <cstdlib>

namespace gnc::trajectory_update {

namespace {

std::size_t length(const char* s) { return std::char_traits<char>::length(s); }

}  // namespace

std::string verdict_text(const std::string& outcome, double tau) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f)", tau);
  return outcome + kVerdictTauTag + buf;
}

// "OUTCOME (tau X)" -> outcome, tau; anything else -> the whole text, tau -1.
Verdict parse_verdict(const std::string& text) {
  Verdict v;
  v.outcome = text;
  const std::string::size_type at = text.rfind(kVerdictTauTag);
  if (at == std::string::npos || text.back() != ')') return v;
  const std::string num = text.substr(at + length(kVerdictTauTag));
  char* end = nullptr;
  const double tau = std::strtod(num.c_str(), &end);
  if (end == num.c_str() || *end != ')' || end[1] != '\0') return v;
  v.outcome = text.substr(0, at);
  v.tau = tau;
  return v;
}

}  // namespace gnc::trajectory_update
