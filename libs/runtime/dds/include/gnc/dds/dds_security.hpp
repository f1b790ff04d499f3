// DDS-Security of a participant (docs/security.md): the files of one identity of a keystore
// (libs/runtime/security) and the Fast DDS properties that enable the builtin plugins with them:
// authentication builtin.PKI-DH, access control builtin.Access-Permissions (signed governance
// and permissions), cryptography builtin.AES-GCM-GMAC. One CA issues the identities and signs
// the governance and permissions documents (identity CA = permissions CA).
#pragma once

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace gnc::dds {

struct SecurityFiles {
  std::string identity;     // the identity's name (its certificate's CN), for messages
  std::string ca;           // CA certificate (PEM): identity CA, and permissions CA unless...
  std::string permissions_ca;  // ... this is set (a CA of its own for governance and permissions)
  std::string certificate;  // the identity's certificate (PEM), issued by the CA
  std::string private_key;  // its private key (PEM)
  std::string governance;   // governance document, S/MIME signed by the CA
  std::string permissions;  // the identity's permissions, S/MIME signed by the CA
};

// Throws std::invalid_argument when a path is not absolute (Fast DDS reads file:// URIs).
void validate(const SecurityFiles& f);

// Adds the plugin properties (validated paths as file:// URIs) to the participant QoS.
void add_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& f);

}  // namespace gnc::dds
