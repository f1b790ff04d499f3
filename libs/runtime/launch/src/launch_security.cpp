#include "gnc/launch/launch_security.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "gnc/launch/process_roles.hpp"
#include "gnc/nodes/topology.hpp"
#include "gnc/security/ephemeral_keystore.hpp"

namespace gnc::launch {

namespace {

std::vector<std::string> topics_where(const std::set<msg::NodeId>& roles,
                                      const std::set<msg::NodeId>& (*who)(msg::Topic)) {
  std::vector<std::string> out;
  for (int i = 0; i < msg::kTopicCount; ++i) {
    const auto t = static_cast<msg::Topic>(i);
    for (msg::NodeId r : roles)
      if (who(t).count(r)) {
        out.push_back(msg::topic_name(t));
        break;
      }
  }
  return out;
}

std::vector<std::string> all_topics() {
  std::vector<std::string> out;
  for (int i = 0; i < msg::kTopicCount; ++i) out.push_back(msg::topic_name(static_cast<msg::Topic>(i)));
  return out;
}

bool leon2_target(const scenario::Scenario& s) { return s.guidance.target == scenario::GuidanceTarget::Leon2Qemu; }

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

const std::string kRefusedPrefix = "refused-participants-";

long long now_s() {
  return std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

security::Grant role_grant(const std::string& identity, const std::set<msg::NodeId>& roles) {
  return {identity, topics_where(roles, &nodes::publishers), topics_where(roles, &nodes::subscribers)};
}

security::Grant recorder_grant() { return {kRecorderIdentity, {}, all_topics()}; }
security::Grant replay_grant() { return {kReplayIdentity, all_topics(), all_topics()}; }

std::string process_identity(msg::NodeId process, const scenario::Scenario& s) {
  if (leon2_target(s) && process == msg::NodeId::DragTracking) return kBridgeIdentity;
  return msg::node_name(process);
}

std::vector<security::Grant> launch_grants(const scenario::Scenario& s, bool recording) {
  std::vector<security::Grant> g;
  for (const auto& [id, roles] : launch_processes(s)) g.push_back(role_grant(process_identity(id, s), roles));
  if (recording) g.push_back(recorder_grant());
  return g;
}

std::vector<security::Grant> standard_grants() {
  using msg::NodeId;
  std::vector<security::Grant> g;
  for (NodeId n : {NodeId::Environment, NodeId::Navigation, NodeId::TrajectoryUpdate, NodeId::DragTracking})
    g.push_back(role_grant(msg::node_name(n), {n}));
  g.push_back(role_grant(kBridgeIdentity, {NodeId::DragTracking, NodeId::TrajectoryUpdate}));
  g.push_back(recorder_grant());
  g.push_back(replay_grant());
  return g;
}

void check_grant(const security::KeystoreInfo& k, const std::filesystem::path& dir, const security::Grant& needed,
                 int domain) {
  const std::string where = "keystore " + dir.string() + ": ";
  const security::Grant* have = k.grant(needed.identity);
  if (!have) throw std::invalid_argument(where + "no identity '" + needed.identity + "'");
  for (const std::string& t : needed.publish)
    if (!contains(have->publish, t))
      throw std::invalid_argument(where + "identity '" + needed.identity + "' may not publish " + t);
  for (const std::string& t : needed.subscribe)
    if (!contains(have->subscribe, t))
      throw std::invalid_argument(where + "identity '" + needed.identity + "' may not subscribe to " + t);
  if (domain < k.domains.first || domain > k.domains.last)
    throw std::invalid_argument(where + "serves domains " + std::to_string(k.domains.first) + ".." +
                                std::to_string(k.domains.last) + ", not " + std::to_string(domain));
  if (k.not_after <= now_s()) throw std::invalid_argument(where + "its certificates have expired");
}

LaunchSecurity::LaunchSecurity(const scenario::Scenario& s, int domain, bool recording, std::ostream& err)
    : mode_(s.transport.security.mode) {
  if (mode_ == scenario::SecurityMode::Off) return;
  const std::vector<security::Grant> grants = launch_grants(s, recording);
  identities_ = grants.size();
  if (mode_ == scenario::SecurityMode::Keystore) {
    keystore_ = s.transport.security.keystore;
    const security::KeystoreInfo k = security::read_keystore(keystore_);
    for (const security::Grant& g : grants) check_grant(k, keystore_, g, domain);
    return;
  }
  const security::StaleKeystores stale = security::remove_stale_keystores();
  for (const auto& p : stale.removed) err << "removed the keystore a killed launch left: " << p.string() << "\n";
  for (const auto& k : stale.kept) err << "left alone (not provably a stale gnc keystore): " << k << "\n";
  ephemeral_ = std::make_unique<security::EphemeralKeystore>(grants, domain);
  keystore_ = ephemeral_->dir();
}

LaunchSecurity::~LaunchSecurity() = default;

std::vector<std::string> LaunchSecurity::node_args() const {
  if (mode_ == scenario::SecurityMode::Off) return {};
  return {"--keystore", keystore_.string()};
}

std::optional<dds::SecurityFiles> LaunchSecurity::identity(const std::string& name) const {
  if (mode_ == scenario::SecurityMode::Off) return std::nullopt;
  return security::identity_files(keystore_, name);
}

std::string LaunchSecurity::describe() const {
  switch (mode_) {
    case scenario::SecurityMode::Off:
      return "OFF (transport.security: off): no authentication, no access control, no encryption; any process that "
             "reaches the domain can read and steer this run";
    case scenario::SecurityMode::Keystore:
      return "DDS-Security, keystore " + keystore_.string();
    case scenario::SecurityMode::Ephemeral:
      break;
  }
  return "DDS-Security, ephemeral keystore (" + std::to_string(identities_) + " identities, removed at the end)";
}

std::optional<dds::SecurityFiles> process_security(msg::NodeId process, const scenario::Scenario& s,
                                                   const std::string& keystore_arg) {
  switch (s.transport.security.mode) {
    case scenario::SecurityMode::Off:
      return std::nullopt;
    case scenario::SecurityMode::Ephemeral:
      if (keystore_arg.empty())
        throw std::invalid_argument(
            "transport.security is ephemeral: the launch's keystore must be given with --keystore (gnc launch does)");
      break;
    case scenario::SecurityMode::Keystore:
      break;
  }
  const std::filesystem::path dir(keystore_arg.empty() ? s.transport.security.keystore : keystore_arg);
  return security::identity_files(dir, process_identity(process, s));
}

void write_refused(const std::filesystem::path& out_dir, msg::NodeId node,
                   const std::vector<dds::RefusedParticipant>& refused) {
  if (refused.empty()) return;
  std::ofstream f(out_dir / (kRefusedPrefix + msg::node_name(node) + ".txt"));
  for (const dds::RefusedParticipant& r : refused) f << r.guid_prefix << '\t' << r.reason << "\n";
}

std::map<std::string, Refused> collect_refused(const std::filesystem::path& out_dir) {
  std::map<std::string, Refused> by_guid;
  using msg::NodeId;
  for (NodeId id : {NodeId::Environment, NodeId::Navigation, NodeId::TrajectoryUpdate, NodeId::DragTracking}) {
    const char* node = msg::node_name(id);
    const std::filesystem::path p = out_dir / (kRefusedPrefix + node + ".txt");
    std::ifstream f(p);
    if (!f) continue;
    for (std::string line; std::getline(f, line);) {
      const auto tab = line.find('\t');
      if (tab == std::string::npos) continue;
      Refused& r = by_guid[line.substr(0, tab)];
      if (r.by.empty()) r.reason = line.substr(tab + 1);
      r.by.push_back(node);
    }
    f.close();
    std::filesystem::remove(p);
  }
  return by_guid;
}

}  // namespace gnc::launch
