#include "gnc/dds/dds_security.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace gnc::dds {

namespace {
std::vector<std::pair<const char*, const std::string*>> paths(const SecurityFiles& f) {
  return {{"ca", &f.ca},
          {"certificate", &f.certificate},
          {"private_key", &f.private_key},
          {"governance", &f.governance},
          {"permissions", &f.permissions}};
}
}  // namespace

void validate(const SecurityFiles& f) {
  if (!f.permissions_ca.empty() && f.permissions_ca.front() != '/')
    throw std::invalid_argument("SecurityFiles.permissions_ca = \"" + f.permissions_ca + "\" of identity '" +
                                f.identity + "' is not an absolute path");
  for (const auto& [key, path] : paths(f))
    if (path->empty() || path->front() != '/')
      throw std::invalid_argument("SecurityFiles." + std::string(key) + " = \"" + *path + "\" of identity '" +
                                  f.identity + "' is not an absolute path");
}

void add_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& f) {
  validate(f);
  auto& p = qos.properties().properties();
  auto set = [&p](const std::string& name, const std::string& value) { p.emplace_back(name, value); };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.", access = "dds.sec.access.builtin.Access-Permissions.";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set(auth + "identity_ca", "file://" + f.ca);
  set(auth + "identity_certificate", "file://" + f.certificate);
  set(auth + "private_key", "file://" + f.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set(access + "permissions_ca", "file://" + (f.permissions_ca.empty() ? f.ca : f.permissions_ca));
  set(access + "governance", "file://" + f.governance);
  set(access + "permissions", "file://" + f.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace gnc::dds
