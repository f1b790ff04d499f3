// The launch identity: a MAC that binds a participant's claims to its GUID; a launch member's
// bus admits only members on their own topics, does not count strangers' endpoints, and lists
// the strangers it saw.
#include "gnc/dds/launch_identity.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "gnc/dds/dds_bus.hpp"
#include "samples.hpp"

namespace gnc::dds {
namespace {

using msg::NodeId;
using msg::Topic;

LaunchMembership member(const LaunchKey& key, const std::string& process, std::set<NodeId> roles) {
  LaunchMembership m{key, process, std::move(roles), {}, {}, {}, false};
  m.publishers[static_cast<int>(Topic::TruthState)] = {NodeId::Environment};
  m.publishers[static_cast<int>(Topic::BankCommand)] = {NodeId::DragTracking};
  m.publishers[static_cast<int>(Topic::NodeStatus)] = {NodeId::Environment, NodeId::Navigation, NodeId::DragTracking};
  return m;
}

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

const GuidPrefix kGuid{1, 15, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
const GuidPrefix kOtherGuid{1, 15, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12};

TEST(LaunchIdentity, TheMacBindsTheClaimsToTheKeyAndTheGuid) {
  const LaunchKey key = LaunchKey::generate();
  const LaunchMembership m = member(key, "drag_tracking", {NodeId::DragTracking, NodeId::TrajectoryUpdate});
  const std::vector<std::uint8_t> data = identity_user_data(m, kGuid);
  const PeerIdentity own = read_identity(key, data, kGuid);
  EXPECT_EQ(own.kind, PeerIdentity::Kind::Member);
  EXPECT_EQ(own.process, "drag_tracking");
  EXPECT_EQ(own.roles, (std::set<NodeId>{NodeId::DragTracking, NodeId::TrajectoryUpdate}));
  // The same user_data on another participant: a copycat.
  EXPECT_EQ(read_identity(key, data, kOtherGuid).kind, PeerIdentity::Kind::Unverified);
  EXPECT_EQ(read_identity(key, data, kOtherGuid).text(),
            "claims to be drag_tracking of this launch, but its MAC does not check");
  // Another launch's key: its id differs.
  const LaunchKey other = LaunchKey::generate();
  EXPECT_EQ(read_identity(other, data, kGuid).kind, PeerIdentity::Kind::Other);
  EXPECT_EQ(read_identity(other, data, kGuid).text(), "identity of another launch (id " + key.id() + ")");
  // A claim changed after signing (a role added) does not check.
  std::string text(data.begin(), data.end());
  text.replace(text.find("roles="), 6, "roles=environment,");
  EXPECT_EQ(read_identity(key, bytes(text), kGuid).kind, PeerIdentity::Kind::Unverified);
  EXPECT_EQ(read_identity(key, {}, kGuid).kind, PeerIdentity::Kind::None);
  EXPECT_EQ(read_identity(key, bytes("anything else"), kGuid).text(), "no launch identity");
}

TEST(LaunchIdentity, AnExternalProcessClaimsItsRolesWithThePublicLaunchId) {
  const LaunchKey key = LaunchKey::generate();
  const std::string claim = external_user_data(key.id(), {NodeId::DragTracking});
  EXPECT_EQ(claim, "gnc-external/1;id=" + key.id() + ";roles=drag_tracking");
  const PeerIdentity p = read_identity(key, bytes(claim), kGuid);
  EXPECT_EQ(p.kind, PeerIdentity::Kind::Claimant);  // admitted or not: the bus decides
  EXPECT_EQ(p.roles, std::set<NodeId>{NodeId::DragTracking});
  EXPECT_EQ(p.text(), "claims the external role drag_tracking of this launch");
  // Another launch's id, no role, an unknown role.
  EXPECT_EQ(read_identity(LaunchKey::generate(), bytes(claim), kGuid).kind, PeerIdentity::Kind::Other);
  EXPECT_EQ(read_identity(key, bytes("gnc-external/1;id=" + key.id() + ";roles="), kGuid).kind, PeerIdentity::Kind::None);
  EXPECT_EQ(read_identity(key, bytes("gnc-external/1;id=" + key.id() + ";roles=pilot"), kGuid).kind,
            PeerIdentity::Kind::None);
}

TEST(LaunchIdentity, KeysAreRandomHexWithAPublicIdThatDoesNotRevealThem) {
  const LaunchKey a = LaunchKey::generate(), b = LaunchKey::generate();
  EXPECT_NE(a.hex(), b.hex());
  EXPECT_EQ(a.hex().size(), 64u);
  EXPECT_EQ(a.id().size(), 16u);
  EXPECT_EQ(a.hex().find(a.id()), std::string::npos);
  EXPECT_EQ(LaunchKey::from_hex(a.hex()), a);
  EXPECT_EQ(LaunchKey::from_hex(a.hex()).id(), a.id());
  EXPECT_THROW(LaunchKey::from_hex("abc"), std::invalid_argument);
  EXPECT_THROW(LaunchKey::from_hex(std::string(64, 'g')), std::invalid_argument);
  EXPECT_THROW(identity_user_data(member(a, "bad name;x", {}), kGuid), std::invalid_argument);
}

TEST(LaunchIdentity, OnlyTheRolesThatPublishATopicAreAdmittedOnIt) {
  const LaunchMembership m = member(LaunchKey::generate(), "environment", {NodeId::Environment});
  EXPECT_TRUE(admits(m, msg::BankCommand{}, {NodeId::DragTracking}));
  EXPECT_FALSE(admits(m, msg::BankCommand{}, {NodeId::Navigation}));
  EXPECT_FALSE(admits(m, msg::BankCommand{}, {}));
  // A status speaks for one of the sender's roles only.
  EXPECT_TRUE(admits(m, msg::NodeStatus{NodeId::Navigation, msg::NodeState::Failed, 0, 0, ""}, {NodeId::Navigation}));
  EXPECT_FALSE(admits(m, msg::NodeStatus{NodeId::DragTracking, msg::NodeState::Failed, 0, 0, ""}, {NodeId::Navigation}));
}

DdsConfig config(int domain, std::optional<LaunchMembership> launch = std::nullopt) {
  DdsConfig c;
  c.domain_id = domain;
  c.timeout_s = 5.0;
  c.launch = std::move(launch);
  return c;
}

// Dispatches what arrives at the buses until pred holds (true) or 10 s have passed (false).
template <typename Pred>
bool until(std::initializer_list<DdsBus*> buses, Pred pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    for (DdsBus* b : buses) b->poll(0.02);
  }
  return true;
}

std::uint64_t refused_from(const DdsBus& bus, const std::string& name) {
  for (const ForeignParticipant& p : bus.foreign_participants())
    if (p.name == name) return p.refused;
  return 0;
}

TEST(LaunchIdentity, AMembersBusAdmitsOnlyMembersOnTheirTopicsAndListsTheStrangers) {
  const int d = test::private_domain();
  const LaunchKey key = LaunchKey::generate();
  DdsBus env(config(d, member(key, "environment", {NodeId::Environment})), "env");
  DdsBus nav(config(d, member(key, "navigation", {NodeId::Navigation})), "nav");
  DdsBus stranger(config(d), "stranger");
  const LaunchKey other_key = LaunchKey::generate();
  DdsBus other_launch(config(d, member(other_key, "environment", {NodeId::Environment})), "other");
  std::vector<msg::Message> at_nav, at_env;
  nav.subscribe(Topic::TruthState, [&](const msg::Message& m) { at_nav.push_back(m); });
  env.subscribe(Topic::BankCommand, [&](const msg::Message& m) { at_env.push_back(m); });
  env.subscribe(Topic::NodeStatus, [&](const msg::Message& m) { at_env.push_back(m); });
  for (DdsBus* b : {&env, &stranger, &other_launch}) b->advertise(Topic::TruthState);
  for (DdsBus* b : {&nav, &stranger}) b->advertise(Topic::BankCommand);
  for (DdsBus* b : {&nav, &stranger}) b->advertise(Topic::NodeStatus);
  // A bus without a launch counts every remote endpoint; a member's, members' only.
  ASSERT_TRUE(stranger.wait_matched({Topic::TruthState, Topic::BankCommand, Topic::NodeStatus}, 1, 10.0));
  ASSERT_TRUE(nav.wait_matched({Topic::TruthState}, 1, 10.0));
  ASSERT_TRUE(env.wait_matched({Topic::NodeStatus}, 1, 10.0));

  // Strangers' samples, until each was seen (and refused) once.
  ASSERT_TRUE(until({&nav, &env}, [&] {
    stranger.publish(msg::TruthState{});
    other_launch.publish(msg::TruthState{});
    stranger.publish(msg::BankCommand{});
    stranger.publish(msg::NodeStatus{NodeId::Navigation, msg::NodeState::Failed, 0, 0, "forged"});
    return refused_from(nav, "stranger") > 0 && refused_from(nav, "other") > 0 && refused_from(env, "stranger") > 1;
  }));
  EXPECT_EQ(stranger.matched_readers(Topic::TruthState), 1);
  EXPECT_EQ(nav.matched_writers(Topic::TruthState), 1);  // three writers matched, one counts
  // Matching counts the roles: navigation's BankCommand writer is a member's, but navigation does
  // not command the bank.
  EXPECT_EQ(env.matched_writers(Topic::BankCommand), 0);
  // A member's samples: on its own topics only, and a status in its own name only.
  msg::TruthState t;
  t.tick = 7;
  env.publish(t);
  nav.publish(msg::BankCommand{});  // navigation does not command the bank
  nav.publish(msg::NodeStatus{NodeId::DragTracking, msg::NodeState::Failed, 0, 0, "not mine"});
  nav.publish(msg::NodeStatus{NodeId::Navigation, msg::NodeState::Running, 0, 0, "mine"});
  ASSERT_TRUE(until({&nav, &env}, [&] { return !at_nav.empty() && !at_env.empty(); }));
  const auto settle = std::chrono::steady_clock::now() + std::chrono::seconds(1);  // anything else on its way
  while (std::chrono::steady_clock::now() < settle) {
    nav.poll(0.02);
    env.poll(0.02);
  }
  ASSERT_EQ(at_nav.size(), 1u);
  EXPECT_EQ(std::get<msg::TruthState>(at_nav[0]).tick, 7u);
  ASSERT_EQ(at_env.size(), 1u);
  EXPECT_EQ(std::get<msg::NodeStatus>(at_env[0]).message, "mine");

  std::map<std::string, ForeignParticipant> seen;
  for (const ForeignParticipant& p : nav.foreign_participants()) seen[p.name] = p;
  ASSERT_EQ(seen.size(), 2u);  // env is a member
  EXPECT_EQ(seen["stranger"].identity, "no launch identity");
  EXPECT_TRUE(seen["stranger"].writes.count("gnc/truth_state"));
  EXPECT_TRUE(seen["stranger"].writes.count("gnc/bank_command"));
  EXPECT_EQ(seen["other"].identity, "identity of another launch (id " + other_key.id() + ")");
  EXPECT_TRUE(stranger.foreign_participants().empty());  // no launch to compare with
}

}  // namespace
}  // namespace gnc::dds
