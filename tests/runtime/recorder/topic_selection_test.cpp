// select_topics: default all, names, regex, their union, and the errors for bad input.
#include <gtest/gtest.h>

#include <stdexcept>

#include "gnc/recorder/topic_selection.hpp"

using gnc::msg::Topic;
using gnc::recorder::select_topics;

TEST(TopicSelection, DefaultIsAllEightInIdOrder) {
  const auto t = select_topics({}, "");
  ASSERT_EQ(t.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(static_cast<int>(t[i]), i);
}

TEST(TopicSelection, NamesAndRegexAreUnited) {
  EXPECT_EQ(select_topics({"gnc/imu", "gnc/tick"}, ""), (std::vector<Topic>{Topic::Tick, Topic::ImuSample}));
  EXPECT_EQ(select_topics({}, "^gnc/(truth|nav)_"), (std::vector<Topic>{Topic::TruthState, Topic::NavEstimate}));
  EXPECT_EQ(select_topics({"gnc/run_result"}, "status$"), (std::vector<Topic>{Topic::NodeStatus, Topic::RunResult}));
}

TEST(TopicSelection, BadInputNamesTheOption) {
  try {
    select_topics({"gnc/ticks"}, "");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--topics: unknown topic 'gnc/ticks'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(select_topics({}, "("), std::invalid_argument);
  EXPECT_THROW(select_topics({}, "^nothing$"), std::invalid_argument);
}
