// Any text gives either a Scenario or one ScenarioError (never another exception): seeded
// random byte mutations of the shipped nominal scenario.
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "expect_error.hpp"

namespace gnc::scenario::test {
namespace {

TEST(Mutations, OnlyScenarioErrorsEscape) {
  std::ifstream in(std::string(GNC_SCENARIOS_DIR) + "/mpl_nominal.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string original = buf.str();
  ASSERT_FALSE(original.empty());
  const std::string alphabet = "-:[]{},#&*!|>'\"%@` \n\t.0123456789eaz~";
  std::mt19937_64 rng(2024);
  int errors = 0, accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string text = original;
    int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      size_t pos = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: text.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        default: text.erase(pos, 1); break;
      }
    }
    try {
      parse_scenario(text, "m.yaml", GNC_SCENARIOS_DIR);
      ++accepted;
    } catch (const ScenarioError& e) {
      ++errors;
      EXPECT_EQ(std::string(e.what()).rfind("m.yaml:", 0), 0u) << e.what();
      EXPECT_GE(e.line(), 1) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what() << "\n" << text;
    }
  }
  EXPECT_GT(errors, 100);
  EXPECT_GT(accepted, 100);  // comments and equivalent spellings survive mutation
}

}  // namespace
}  // namespace gnc::scenario::test
