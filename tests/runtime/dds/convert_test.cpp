// Conversion gnc::msg -> gnc::idl -> gnc::msg of every topic, every field.
#include "gnc/dds/convert.hpp"

#include <gtest/gtest.h>

#include "samples.hpp"

namespace gnc::dds {
namespace {

msg::Message round_trip(const msg::Message& m) {
  return std::visit([](const auto& v) -> msg::Message { return from_idl(to_idl(v)); }, m);
}

TEST(DdsConvert, EveryTopicAndFieldSurvivesARoundTrip) {
  const auto samples = test::make_samples(7);
  std::vector<int> per_topic(msg::kTopicCount, 0);
  for (const msg::Message& m : samples) {
    EXPECT_TRUE(test::equal(round_trip(m), m)) << msg::topic_name(msg::topic_of(m));
    ++per_topic[m.index()];
  }
  for (int n : per_topic) EXPECT_GE(n, 2);  // every topic covered
}

TEST(DdsConvert, SamplesOfDifferentOriginsDiffer) {
  // Guards the round-trip test: equal() must see a difference in any field.
  const auto a = test::make_samples(1), b = test::make_samples(2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_FALSE(test::equal(a[i], b[i])) << i;
  auto r = std::get<msg::ReferenceTrajectory>(a[4]);
  r.bank_rad.back() += 1e-12;
  EXPECT_FALSE(test::equal(r, a[4]));
}

TEST(DdsConvert, IdlFieldsHoldTheSameValues) {
  msg::ReferenceTrajectory r;
  r.seq = 42;
  r.source = msg::ReferenceSource::Sensitivity;
  r.reason = "converged";
  r.drag_mps2 = {1.0, 2.5};
  const idl::ReferenceTrajectory d = to_idl(r);
  EXPECT_EQ(d.seq(), 42u);
  EXPECT_EQ(d.source(), idl::REFERENCE_SOURCE_SENSITIVITY);
  EXPECT_EQ(d.reason(), "converged");
  EXPECT_EQ(d.drag_mps2(), (std::vector<double>{1.0, 2.5}));

  const idl::NodeStatus s =
      to_idl(msg::NodeStatus{msg::NodeId::TrajectoryUpdate, msg::NodeState::Done, 3, 4, "x"});
  EXPECT_EQ(s.node(), idl::NODE_ID_TRAJECTORY_UPDATE);
  EXPECT_EQ(s.state(), idl::NODE_STATE_DONE);
  EXPECT_EQ(to_idl(msg::RunResult{msg::RunStatus::Failed, "", 0, 0, 0, 0, 0, 0, 0}).status(),
            idl::RUN_STATUS_FAILED);
}

TEST(DdsConvert, OutOfRangeEnumIsRejectedWithTheFieldName) {
  idl::NodeStatus s;
  s.state(static_cast<idl::NodeState>(9));
  try {
    from_idl(s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("NodeStatus.state = 9"), std::string::npos) << e.what();
  }
  idl::RunResult r;
  r.status(static_cast<idl::RunStatus>(2));
  EXPECT_THROW(from_idl(r), std::invalid_argument);
}

}  // namespace
}  // namespace gnc::dds
