// DDS-Security between processes (DdsBus with a keystore identity, dds_security.hpp): the
// environment's bus of a secured domain reads bank commands only from a participant whose
// identity the run's CA issued and whose permissions (signed by that CA) let it write them.
// Every other writer is refused, and the refusal of a participant that fails authentication
// is reported (DdsBus::refused_participants). The first case is the control: a permitted
// writer does get through, so the refusals are not an artefact of the test.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/launch/launch_security.hpp"
#include "intruder.hpp"
#include "samples.hpp"

namespace fs = std::filesystem;
using namespace gnc;
using security::test::Intruder;

namespace {

// The keystores of this test process (made on first use, removed at exit).
fs::path keystore(const std::string& name) {
  struct Made {
    std::vector<fs::path> dirs;
    ~Made() {
      for (const fs::path& d : dirs) fs::remove_all(d);
    }
  };
  static Made made;
  const fs::path d = fs::temp_directory_path() / ("gnc_secure_bus_test_" + std::to_string(::getpid()) + "_" + name);
  if (!fs::exists(d)) {
    security::KeystoreOptions o;
    o.grants = launch::standard_grants();
    security::create_keystore(d, o);
    made.dirs.push_back(d);
  }
  return d;
}

struct Seen {
  int bank_commands = 0;
  int statuses = 0;
  std::vector<std::string> refused;  // GUID prefixes
};

// The environment's side for `seconds`, on a secured domain with the run's keystore.
Seen victim(int domain, double seconds, const std::string& guid_wanted = {}) {
  dds::DdsConfig cfg;
  cfg.domain_id = domain;
  cfg.security = security::identity_files(keystore("run"), "environment");
  dds::DdsBus bus(cfg, "victim");
  Seen s;
  bus.subscribe(msg::Topic::BankCommand, [&s](const msg::Message&) { ++s.bank_commands; });
  bus.subscribe(msg::Topic::NodeStatus, [&s](const msg::Message&) { ++s.statuses; });
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    bus.poll(0.05);
    // The control ends as soon as its samples arrived.
    if (guid_wanted == "any" && s.bank_commands > 0) break;
  }
  for (const dds::RefusedParticipant& r : bus.refused_participants()) s.refused.push_back(r.guid_prefix);
  return s;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

constexpr double kAttack_s = 6.0;  // handshakes take well under a second on loopback

}  // namespace

TEST(SecureBus, APermittedIdentityGetsThrough) {
  const int d = dds::test::private_domain();
  Intruder writer(d, {"bank,status", "keystore", keystore("run").string(), "drag_tracking"});
  const Seen s = victim(d, 20.0, "any");
  const nlohmann::json r = writer.stop();
  EXPECT_GT(s.bank_commands, 0);
  EXPECT_EQ(r["refused_endpoints"].size(), 0u) << r.dump();
  EXPECT_FALSE(contains(s.refused, r["guid_prefix"]));
}

TEST(SecureBus, AnUnauthenticatedParticipantIsRefusedAndReported) {
  const int d = dds::test::private_domain();
  Intruder plain(d, {"bank,status,read", "plain"});
  const Seen s = victim(d, kAttack_s);
  const nlohmann::json r = plain.stop();
  EXPECT_EQ(s.bank_commands, 0);
  EXPECT_EQ(s.statuses, 0);
  EXPECT_GT(r["written"].get<int>(), 0) << r.dump();
  EXPECT_EQ(r["matched_readers"].get<int>(), 0) << r.dump();
  EXPECT_EQ(r["read"].get<int>(), 0) << r.dump();
  EXPECT_TRUE(contains(s.refused, r["guid_prefix"])) << r.dump();
}

TEST(SecureBus, AnIdentityOfAnotherCaIsRefusedAndReported) {
  const int d = dds::test::private_domain();
  Intruder other(d, {"bank,status", "keystore", keystore("other").string(), "drag_tracking"});
  const Seen s = victim(d, kAttack_s);
  const nlohmann::json r = other.stop();
  EXPECT_EQ(s.bank_commands, 0);
  EXPECT_EQ(s.statuses, 0);
  EXPECT_EQ(r["matched_readers"].get<int>(), 0) << r.dump();
  EXPECT_TRUE(contains(s.refused, r["guid_prefix"])) << r.dump();
}

// A valid identity may not create a writer its permissions do not grant: navigation may not
// command the bank (its own participant refuses the writer).
TEST(SecureBus, AValidIdentityCannotWriteATopicItIsNotPermitted) {
  const int d = dds::test::private_domain();
  Intruder nav(d, {"bank", "keystore", keystore("run").string(), "navigation"});
  const Seen s = victim(d, kAttack_s);
  const nlohmann::json r = nav.stop();
  EXPECT_EQ(s.bank_commands, 0);
  EXPECT_EQ(r["refused_endpoints"], nlohmann::json::array({"gnc/bank_command"})) << r.dump();
  EXPECT_FALSE(contains(s.refused, r["guid_prefix"]));  // navigation itself is a member of the run
}

// ... and permissions it signed itself (another CA) do not help: the victim checks them
// against the run's CA and refuses the participant.
TEST(SecureBus, SelfSignedPermissionsAreRefusedAndReported) {
  const int d = dds::test::private_domain();
  Intruder forged(d, {"bank,status", "forged", keystore("run").string(), "replay", keystore("other").string()});
  const Seen s = victim(d, kAttack_s);
  const nlohmann::json r = forged.stop();
  EXPECT_EQ(s.bank_commands, 0);
  EXPECT_EQ(s.statuses, 0);
  EXPECT_EQ(r["refused_endpoints"].size(), 0u) << r.dump();  // its own (forged) permissions let it try
  EXPECT_EQ(r["matched_readers"].get<int>(), 0) << r.dump();
  EXPECT_TRUE(contains(s.refused, r["guid_prefix"])) << r.dump();
}
