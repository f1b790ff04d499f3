// The keystore of one launch (docs/security.md): a private folder PARENT/gnc-keystore-XXXXXX
// (mkdtemp, 0700) holding a fresh CA and the launch's identities for one domain, without the CA
// key (no identity can be added to it). The folder and every file in it are removed when the
// EphemeralKeystore is destroyed (normal end, failed run, exception).
//
// A launcher killed by SIGKILL cannot remove it: the folder stays, with identities that only
// this user can read, valid for the one domain id of that launch and for one day. The next
// launch removes it (remove_stale_keystores) once it is provably ours and stale: a folder of
// this user named gnc-keystore-*, mode 0700, holding only the files a keystore holds and the
// lock file gnc-keystore.lock, whose exclusive flock no live process holds (the creating
// launcher holds it for the keystore's lifetime; close-on-exec, so node processes do not).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gnc/security/keystore.hpp"

namespace gnc::security {

inline constexpr const char* kEphemeralPrefix = "gnc-keystore-";

// Where ephemeral keystores are made: $XDG_RUNTIME_DIR when it is a folder of this user that
// others cannot enter, else the temporary folder (TMPDIR, /tmp).
std::filesystem::path default_keystore_parent();

class EphemeralKeystore {
 public:
  // Throws std::runtime_error when the folder or a file cannot be made.
  EphemeralKeystore(const std::vector<Grant>& grants, int domain_id,
                    const std::filesystem::path& parent = default_keystore_parent());
  ~EphemeralKeystore();  // removes the folder (never throws)
  EphemeralKeystore(const EphemeralKeystore&) = delete;
  EphemeralKeystore& operator=(const EphemeralKeystore&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  dds::SecurityFiles files(const std::string& identity) const { return identity_files(dir_, identity); }

 private:
  void remove() noexcept;
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

struct StaleKeystores {
  std::vector<std::filesystem::path> removed;
  std::vector<std::string> kept;  // "PATH: why it was not removed" (not provably ours)
};

// Removes the ephemeral keystores earlier launches left in `parent` (see above); folders that
// are in use (lock held) are skipped silently, folders that are not provably ours are kept and
// listed in `kept`.
StaleKeystores remove_stale_keystores(const std::filesystem::path& parent = default_keystore_parent());

}  // namespace gnc::security
