// A DDS-Security keystore (docs/security.md): one CA, and per identity an ECDSA P-256 key, a
// certificate issued by the CA and permissions signed by it, plus the governance document of
// the domains it serves. Created with libcrypto; every file 0600, every folder 0700.
//
//   DIR/gnc-keystore.json                 what it is: kind, domains, validity, identities and grants
//   DIR/ca.cert.pem                       identity CA = permissions CA
//   DIR/ca.key.pem                        lasting keystores only (to add identities later)
//   DIR/governance.p7s                    governance, S/MIME signed by the CA
//   DIR/identities/NAME/cert.pem          certificate, CN=NAME
//   DIR/identities/NAME/key.pem           private key
//   DIR/identities/NAME/permissions.p7s   permissions of NAME (grant), signed by the CA
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gnc/dds/dds_security.hpp"

namespace gnc::security {

inline constexpr const char* kMarkerFile = "gnc-keystore.json";
inline constexpr const char* kLockFile = "gnc-keystore.lock";  // ephemeral keystores (ephemeral_keystore.hpp)

// What one identity may do on the keystore's domains: the topics it may publish (create
// writers of) and subscribe to (create readers of); everything else is denied.
struct Grant {
  std::string identity;  // certificate CN and folder name: letters, digits, '_', '-'
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

struct DomainRange {
  int first = 0;
  int last = 232;
};

enum class KeystoreKind { Lasting, Ephemeral };

struct KeystoreOptions {
  std::vector<Grant> grants;
  DomainRange domains;
  int days = 365;  // validity of the certificates and permissions
  KeystoreKind kind = KeystoreKind::Lasting;  // ephemeral: the CA key is never written
};

struct KeystoreInfo {
  KeystoreKind kind = KeystoreKind::Lasting;
  DomainRange domains;
  long long not_after = 0;  // seconds since the epoch (certificates and permissions)
  std::vector<Grant> grants;
  const Grant* grant(const std::string& identity) const;  // nullptr: no such identity
};

// Creates the keystore in `dir`, which must not exist or be an empty folder (or hold only
// kLockFile); it is made 0700.
// Throws std::invalid_argument for bad options or an existing non-empty `dir`, and
// std::runtime_error when a file cannot be written or OpenSSL fails.
void create_keystore(const std::filesystem::path& dir, const KeystoreOptions& o);

// Reads DIR/gnc-keystore.json and checks that the files of every identity are there, are
// regular files and not readable by others. Throws std::invalid_argument naming DIR and what
// is wrong ("not a gnc keystore", "... is readable by other users", ...).
KeystoreInfo read_keystore(const std::filesystem::path& dir);

// The files of `identity` in the keystore (absolute paths); throws std::invalid_argument when
// the keystore has no such identity.
dds::SecurityFiles identity_files(const std::filesystem::path& dir, const std::string& identity);

const char* to_string(KeystoreKind k);

}  // namespace gnc::security
