// DDS-Security of distributed runs (docs/security.md): who may publish and subscribe to what,
// derived from the topic table (nodes/topology.hpp) and the processes of a launch
// (process_roles.hpp); the keystore of a launch (transport.security: ephemeral, a keystore
// folder, or off); and the identity each process, the recorder and the replay join with.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "gnc/dds/dds_bus.hpp"
#include "gnc/dds/dds_security.hpp"
#include "gnc/msg/messages.hpp"
#include "gnc/scenario/scenario.hpp"
#include "gnc/security/keystore.hpp"

namespace gnc::security {
class EphemeralKeystore;
}

namespace gnc::launch {

inline constexpr const char* kRecorderIdentity = "recorder";
inline constexpr const char* kReplayIdentity = "replay";
inline constexpr const char* kBridgeIdentity = "bridge";

// A process playing `roles` may publish the topics its roles publish and subscribe to the
// topics they read, nothing else.
security::Grant role_grant(const std::string& identity, const std::set<msg::NodeId>& roles);
// The recorder reads every topic and writes none.
security::Grant recorder_grant();
// The replay (a test bench standing in for any node) writes and reads every topic.
security::Grant replay_grant();

// The identity of the process started as `process`: its node name, or "bridge" for the LEON2
// bridge in the drag-tracking node's place.
std::string process_identity(msg::NodeId process, const scenario::Scenario& s);

// An ephemeral keystore's identities: each process of the launch with exactly its roles, and
// the recorder when the launch records.
std::vector<security::Grant> launch_grants(const scenario::Scenario& s, bool recording);
// `gnc security init`: every identity a launch may need (the four nodes, the bridge with the
// drag-tracking and trajectory-update roles it may play, the recorder and the replay).
std::vector<security::Grant> standard_grants();

// Throws std::invalid_argument unless the keystore's identity may do what `needed` does (every
// topic of needed.publish and needed.subscribe), on `domain`, and has not expired.
void check_grant(const security::KeystoreInfo& k, const std::filesystem::path& dir, const security::Grant& needed,
                 int domain);

// The security of one distributed launch.
class LaunchSecurity {
 public:
  // Off: nothing. Ephemeral: removes what killed launches left (a line on err per folder) and
  // makes the launch's keystore for `domain`. Keystore: checks that the folder holds every
  // identity the launch needs, permitted for `domain` (std::invalid_argument otherwise).
  LaunchSecurity(const scenario::Scenario& s, int domain, bool recording, std::ostream& err);
  ~LaunchSecurity();  // removes an ephemeral keystore
  LaunchSecurity(const LaunchSecurity&) = delete;
  LaunchSecurity& operator=(const LaunchSecurity&) = delete;

  scenario::SecurityMode mode() const { return mode_; }
  const std::filesystem::path& keystore() const { return keystore_; }  // empty when off
  // Arguments for every node process (--keystore DIR; none when off).
  std::vector<std::string> node_args() const;
  // The files of one of the keystore's identities (nullopt when off).
  std::optional<dds::SecurityFiles> identity(const std::string& name) const;
  std::optional<dds::SecurityFiles> recorder() const { return identity(kRecorderIdentity); }
  // "ephemeral keystore, 5 identities" / "keystore DIR" / "OFF ..." for the result table.
  std::string describe() const;

 private:
  scenario::SecurityMode mode_;
  std::unique_ptr<security::EphemeralKeystore> ephemeral_;
  std::filesystem::path keystore_;
  std::size_t identities_ = 0;
};

// Node side: the identity files of the process started as `process`, or nullopt when
// transport.security is off. keystore_arg is the node's --keystore (required for ephemeral;
// for a keystore folder it overrides the scenario's). Throws std::invalid_argument.
std::optional<dds::SecurityFiles> process_security(msg::NodeId process, const scenario::Scenario& s,
                                                   const std::string& keystore_arg);

// The participants a node process's bus refused (DdsBus::refused_participants), written at its
// end into its --out folder (refused-participants-<node>.txt, "GUID<TAB>reason" per line) and
// collected by the launcher (the files are removed), by GUID prefix.
struct Refused {
  std::string reason;             // as the first node to refuse it gave it
  std::vector<std::string> by;    // the nodes that refused it
};
void write_refused(const std::filesystem::path& out_dir, msg::NodeId node,
                   const std::vector<dds::RefusedParticipant>& refused);
std::map<std::string, Refused> collect_refused(const std::filesystem::path& out_dir);

}  // namespace gnc::launch
