// The launch identity (docs/topics.md, "Who a node listens to"): the launcher draws a secret key
// per launch and gives it to its node processes (environment GNC_LAUNCH_KEY); each participant of
// the launch announces, in its DDS user_data, the launch's public id, its process name, the
// node roles it publishes for, and a MAC (HMAC-SHA256 with the key) over these and its own GUID
// prefix. A DdsBus that is a member of a launch accepts a sample only from a participant whose
// MAC checks against the key and its GUID, and only on a topic one of its roles publishes; a
// copied user_data does not check on another participant's GUID.
//
// Without DDS-Security this keeps out every participant that does not hold the key (another
// launch, a replay or a recorder on the wrong domain, a copycat of a node's identity); a process
// that forges RTPS packets with a node's GUID is kept out only by DDS-Security.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gnc/msg/messages.hpp"

namespace gnc::dds {

inline constexpr const char* kLaunchKeyEnv = "GNC_LAUNCH_KEY";
// The user_data of a process of the user's own that plays a role of the launch (guidance.external,
// docs/topics.md "Writing your own node"): "gnc-external/1;id=<launch id>;roles=<role>[,<role>]".
inline constexpr const char* kExternalMagic = "gnc-external/1";

using GuidPrefix = std::array<std::uint8_t, 12>;

// A launch's secret: 32 random bytes; id() is public (derived, reveals nothing of the key).
class LaunchKey {
 public:
  static LaunchKey generate();
  // 64 hex digits; throws std::invalid_argument naming what is wrong.
  static LaunchKey from_hex(const std::string& hex);
  // GNC_LAUNCH_KEY, or nullopt when unset; throws std::invalid_argument when malformed.
  static std::optional<LaunchKey> from_environment();
  std::string hex() const;  // the secret, for the launch's child processes
  std::string id() const;   // 16 hex digits: SHA-256 of the key, truncated
  std::string mac(const std::string& text) const;  // HMAC-SHA256, 64 hex digits
  bool operator==(const LaunchKey& o) const { return secret_ == o.secret_; }

 private:
  std::array<std::uint8_t, 32> secret_{};
};

// A participant's place in a launch.
struct LaunchMembership {
  LaunchKey key;
  std::string process;          // e.g. "navigation", "recorder"; letters, digits, '_', '-'
  std::set<msg::NodeId> roles;  // the roles it publishes for (empty: publishes nothing)
  // The roles that publish each topic (the launch's topology): a sample on topic t is admitted
  // only from a member with one of publishers[t] among its roles.
  std::array<std::set<msg::NodeId>, msg::kTopicCount> publishers;
  // The roles that read each topic: a remote reader counts as matched only when its participant
  // plays one of them (or is a member without roles, the launcher's recorder).
  std::array<std::set<msg::NodeId>, msg::kTopicCount> subscribers;
  // The roles played by processes of the user's own (guidance.external). A participant that
  // claims some of them (kExternalMagic user_data with this launch's id) is admitted in them,
  // one participant per role: the first whose claim is admissible; with DDS-Security (the
  // launch's keystore), only once DDS-Security has authenticated it.
  std::set<msg::NodeId> external;
  bool external_needs_authentication = false;
};

// What a remote participant's user_data says, checked against a launch key.
struct PeerIdentity {
  enum class Kind {
    Member,      // this launch: the MAC checks on its GUID
    Unverified,  // claims this launch, the MAC does not check (a copycat, or not yet announced)
    Other,       // another launch's identity
    None,        // no launch identity at all
    Claimant,    // claims external roles of this launch, not (yet) admitted to them
    External,    // admitted to the external roles it claims
  };
  Kind kind = Kind::None;
  std::string launch_id;  // as claimed
  std::string process;    // as claimed
  std::set<msg::NodeId> roles;
  std::string why;  // Claimant: why it is not admitted (yet)
  std::string text() const;  // "no launch identity", "identity of another launch (id …)", ...
};

// The user_data a member announces (its GUID prefix: the MAC binds the identity to it).
std::vector<std::uint8_t> identity_user_data(const LaunchMembership& m, const GuidPrefix& guid);
// A member's or an external claimant's (Kind::Claimant: roles as claimed; whether it is admitted
// is the bus's decision, see LaunchMembership::external).
PeerIdentity read_identity(const LaunchKey& key, const std::vector<std::uint8_t>& user_data, const GuidPrefix& guid);
// The user_data of an external process playing `roles` in the launch with public id `launch_id`.
std::string external_user_data(const std::string& launch_id, const std::set<msg::NodeId>& roles);

// Whether a sample from a member with sender_roles is admitted: one of its roles publishes the
// sample's topic, and a NodeStatus speaks for one of its roles.
bool admits(const LaunchMembership& m, const msg::Message& sample, const std::set<msg::NodeId>& sender_roles);

std::string guid_text(const GuidPrefix& guid);  // "010f.a2b3.c4d5.e6f7.0100.0000"

}  // namespace gnc::dds
