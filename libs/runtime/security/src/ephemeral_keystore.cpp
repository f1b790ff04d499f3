#include "gnc/security/ephemeral_keystore.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <stdexcept>

#include "layout.hpp"

namespace fs = std::filesystem;

namespace gnc::security {

namespace {

bool private_dir_of_mine(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == ::geteuid() && (st.st_mode & 077) == 0;
}

bool regular_file_of_mine(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid();
}

// Every file under `dir` that a keystore holds, deepest first (for removal), or why `dir`
// holds something else (then nothing is listed).
std::string keystore_contents(const fs::path& dir, std::vector<fs::path>& files) {
  const std::set<std::string> top = {std::begin(detail::kTopFiles), std::end(detail::kTopFiles)};
  const std::set<std::string> per_identity = {std::begin(detail::kIdentityFiles), std::end(detail::kIdentityFiles)};
  std::vector<fs::path> found;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n == detail::kIdentities && private_dir_of_mine(e.path())) {
      for (const fs::directory_entry& id : fs::directory_iterator(e.path())) {
        if (!private_dir_of_mine(id.path())) return id.path().string() + " is not a private folder of this user";
        for (const fs::directory_entry& f : fs::directory_iterator(id.path())) {
          if (!per_identity.count(f.path().filename().string()) || !regular_file_of_mine(f.path()))
            return f.path().string() + " is not a keystore file";
          found.push_back(f.path());
        }
        found.push_back(id.path());
      }
      found.push_back(e.path());
    } else if ((top.count(n) || n == kMarkerFile) && regular_file_of_mine(e.path())) {
      found.push_back(e.path());
    } else if (n != kLockFile && n != detail::kPendingLock) {
      return e.path().string() + " is not a keystore file";
    }
  }
  files = std::move(found);
  return {};
}

}  // namespace

fs::path default_keystore_parent() {
  if (const char* x = std::getenv("XDG_RUNTIME_DIR"); x && *x == '/' && private_dir_of_mine(x)) return x;
  return fs::temp_directory_path();
}

EphemeralKeystore::EphemeralKeystore(const std::vector<Grant>& grants, int domain_id, const fs::path& parent) {
  std::string t = (parent / (std::string(kEphemeralPrefix) + "XXXXXX")).string();
  if (!::mkdtemp(t.data())) throw std::runtime_error(t + ": cannot create a private folder: " + std::strerror(errno));
  dir_ = t;
  try {
    // The lock is taken on a file of another name and renamed into place: a stale-keystore
    // cleaner never sees an unlocked lock file of a live keystore.
    const fs::path pending = dir_ / detail::kPendingLock;
    lock_fd_ = ::open(pending.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0 ||
        ::rename(pending.c_str(), (dir_ / kLockFile).c_str()) != 0)
      throw std::runtime_error(dir_.string() + ": cannot lock: " + std::strerror(errno));
    const std::string owner = "gnc ephemeral keystore of pid " + std::to_string(::getpid()) + "\n";
    (void)!::write(lock_fd_, owner.data(), owner.size());
    KeystoreOptions o;
    o.grants = grants;
    o.domains = {domain_id, domain_id};
    o.days = 1;
    o.kind = KeystoreKind::Ephemeral;
    create_keystore(dir_, o);
  } catch (...) {
    remove();
    throw;
  }
}

EphemeralKeystore::~EphemeralKeystore() { remove(); }

void EphemeralKeystore::remove() noexcept {
  if (dir_.empty()) return;
  std::error_code ec;
  fs::remove_all(dir_, ec);  // our own folder: everything in it was written here
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
  dir_.clear();
}

StaleKeystores remove_stale_keystores(const fs::path& parent) {
  StaleKeystores r;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kEphemeralPrefix, 0) != 0 || !private_dir_of_mine(e.path())) continue;
    // A launcher killed while it took the lock leaves it under the pending name.
    fs::path lock = e.path() / kLockFile;
    if (!regular_file_of_mine(lock)) lock = e.path() / detail::kPendingLock;
    if (!regular_file_of_mine(lock)) {
      r.kept.push_back(e.path().string() + ": no " + kLockFile);
      continue;
    }
    const int fd = ::open(lock.c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {  // a live launch holds it
      ::close(fd);
      continue;
    }
    std::vector<fs::path> files;
    const std::string why = keystore_contents(e.path(), files);
    if (!why.empty()) {
      r.kept.push_back(e.path().string() + ": " + why);
      ::close(fd);
      continue;
    }
    bool ok = true;
    for (const fs::path& f : files) ok = fs::remove(f, ec) && ok;
    ok = fs::remove(lock, ec) && ok;
    ::close(fd);
    ok = fs::remove(e.path(), ec) && ok;
    if (ok)
      r.removed.push_back(e.path());
    else
      r.kept.push_back(e.path().string() + ": cannot remove: " + ec.message());
  }
  return r;
}

}  // namespace gnc::security
