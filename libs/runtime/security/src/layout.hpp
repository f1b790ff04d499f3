// Internal: the names of a keystore's files (keystore.hpp shows the layout), in one place for
// the writer, the reader and the stale-keystore cleaner.
#pragma once

namespace gnc::security::detail {

inline constexpr const char* kCaCert = "ca.cert.pem";
inline constexpr const char* kCaKey = "ca.key.pem";
inline constexpr const char* kGovernance = "governance.p7s";
inline constexpr const char* kIdentities = "identities";
inline constexpr const char* kCert = "cert.pem";
inline constexpr const char* kKey = "key.pem";
inline constexpr const char* kPermissions = "permissions.p7s";
// An ephemeral keystore's lock file before it is renamed to kLockFile (ephemeral_keystore.cpp).
inline constexpr const char* kPendingLock = ".lock-pending";
inline constexpr const char* kTopFiles[] = {kCaCert, kCaKey, kGovernance};
inline constexpr const char* kIdentityFiles[] = {kCert, kKey, kPermissions};

}  // namespace gnc::security::detail
