// What a harness does when a property of the code under test does not hold: print what and abort,
// so libFuzzer keeps the input as a crash (the sanitizers report memory and UB errors themselves).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace gnc::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "property violated: %s\n", what.c_str());
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

}  // namespace gnc::fuzz
