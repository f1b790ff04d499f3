// Runs a scenario read that must fail and returns the error for checking.
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "gnc/scenario/load.hpp"

namespace gnc::scenario::test {

inline ScenarioError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no ScenarioError thrown";
  return ScenarioError("", 0, 0, "", "");
}

// Parses text named "t.yaml" (base folder ".") and returns the error it must give.
inline ScenarioError text_error(const std::string& text) {
  return error_of([&] { parse_scenario(text, "t.yaml", "."); });
}

inline Scenario parse_text(const std::string& text) { return parse_scenario(text, "t.yaml", "."); }

}  // namespace gnc::scenario::test
