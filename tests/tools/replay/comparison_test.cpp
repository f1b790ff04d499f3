// compare_outputs against hand-made samples: identical lists, one changed field (its |diff|,
// count and tick), arrays of different length, missing and extra samples; fields_of lists every
// member of a type.
#include <gtest/gtest.h>

#include <cmath>

#include "gnc/replay/comparison.hpp"
#include "gnc/replay/message_fields.hpp"

namespace gnc::replay {
namespace {

std::vector<msg::Message> commands(int n) {
  std::vector<msg::Message> v;
  for (int k = 0; k < n; ++k) {
    msg::BankCommand c;
    c.tick = static_cast<uint32_t>(k);
    c.time_s = 0.1 * k;
    c.bank_cmd_rad = 0.5 + 0.01 * k;
    v.emplace_back(std::in_place_type<msg::BankCommand>, c);  // in place: see tests/runtime/dds/samples.cpp
  }
  return v;
}

TEST(Comparison, IdenticalListsAgree) {
  const Comparison c = compare_outputs(commands(5), commands(5));
  EXPECT_TRUE(c.identical());
  EXPECT_EQ(c.compared, 5u);
  EXPECT_EQ(c.compared_by_topic.at("gnc/bank_command"), 5u);
  EXPECT_NE(comparison_text(c).find("identical"), std::string::npos);
}

TEST(Comparison, ChangedFieldsGiveFirstTickMaxDiffAndCounts) {
  std::vector<msg::Message> b = commands(6);
  std::get<msg::BankCommand>(b[3]).bank_cmd_rad += 0.25;
  std::get<msg::BankCommand>(b[5]).bank_cmd_rad -= 0.5;
  std::get<msg::BankCommand>(b[5]).reversals = 2;
  const Comparison c = compare_outputs(commands(6), b);
  EXPECT_FALSE(c.identical());
  EXPECT_EQ(c.differing, 2u);
  ASSERT_TRUE(c.first_tick.has_value());
  EXPECT_EQ(*c.first_tick, 3);
  EXPECT_NEAR(c.fields.at("gnc/bank_command.bank_cmd_rad").max_abs, 0.5, 1e-15);
  EXPECT_EQ(c.fields.at("gnc/bank_command.bank_cmd_rad").samples, 2u);
  EXPECT_EQ(c.fields.at("gnc/bank_command.reversals").max_abs, 2.0);
  EXPECT_EQ(c.fields.count("gnc/bank_command.lod_cmd"), 0u);
  EXPECT_NE(c.first_detail.find("bank_cmd_rad"), std::string::npos) << c.first_detail;
}

TEST(Comparison, NanEqualsNanButNotANumber) {
  std::vector<msg::Message> a = commands(2), b = commands(2);
  std::get<msg::BankCommand>(a[0]).lod_cmd = std::nan("");
  std::get<msg::BankCommand>(b[0]).lod_cmd = std::nan("");
  EXPECT_TRUE(compare_outputs(a, b).identical());
  std::get<msg::BankCommand>(b[1]).lod_cmd = std::nan("");
  const Comparison c = compare_outputs(a, b);
  EXPECT_EQ(c.differing, 1u);
  EXPECT_EQ(*c.first_tick, 1);
}

TEST(Comparison, MissingAndExtraSamples) {
  const Comparison fewer = compare_outputs(commands(4), commands(3));
  EXPECT_EQ(fewer.missing, 1u);
  EXPECT_EQ(*fewer.first_tick, 3);
  const Comparison more = compare_outputs(commands(3), commands(4));
  EXPECT_EQ(more.extra, 1u);
  EXPECT_FALSE(more.identical());
}

TEST(Comparison, ArraysAreComparedElementwiseAndByLength) {
  msg::ReferenceTrajectory r;
  r.seq = 1;
  r.computed_tick = 7;
  r.drag_mps2 = {1.0, 2.0, 3.0};
  msg::ReferenceTrajectory s = r;
  s.drag_mps2[1] = 2.5;
  Comparison c = compare_outputs({r}, {s});
  EXPECT_EQ(*c.first_tick, 7);
  EXPECT_DOUBLE_EQ(c.fields.at("gnc/reference_trajectory.drag_mps2[]").max_abs, 0.5);
  s.drag_mps2.push_back(4.0);
  c = compare_outputs({r}, {s});
  EXPECT_EQ(c.differing, 1u);
  EXPECT_GT(c.fields.count("gnc/reference_trajectory.drag_mps2.size"), 0u);
}

TEST(MessageFields, EveryMemberIsListed) {
  // Member counts of messages.hpp: a new member must be added to fields_of.
  EXPECT_EQ(fields_of(msg::Tick{}).size(), 4u);
  EXPECT_EQ(fields_of(msg::TruthState{}).size(), 20u);
  EXPECT_EQ(fields_of(msg::ImuSample{}).size(), 4u);
  EXPECT_EQ(fields_of(msg::NavEstimate{}).size(), 18u);
  EXPECT_EQ(fields_of(msg::BankCommand{}).size(), 8u);
  EXPECT_EQ(fields_of(msg::NodeStatus{}).size(), 5u);
  EXPECT_EQ(fields_of(msg::RunResult{}).size(), 9u);
  EXPECT_EQ(fields_of(msg::ReferenceTrajectory{}).size(), 7u + 11u);  // empty arrays: sizes only
}

TEST(MessageFields, TickGroups) {
  EXPECT_EQ(tick_group(msg::NodeStatus{msg::NodeId::Navigation, msg::NodeState::Ready, 0, 0, ""}), kStartGroup);
  EXPECT_EQ(tick_group(msg::NodeStatus{msg::NodeId::TrajectoryUpdate, msg::NodeState::Running, 100, 1, ""}), 100);
  EXPECT_EQ(tick_group(msg::RunResult{}), kEndGroup);
  msg::ReferenceTrajectory r;
  r.computed_tick = 200;
  r.valid_from_tick = 201;
  EXPECT_EQ(tick_group(r), 200);
}

}  // namespace
}  // namespace gnc::replay
