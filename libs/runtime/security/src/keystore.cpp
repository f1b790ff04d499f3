#include "gnc/security/keystore.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "documents.hpp"
#include "layout.hpp"
#include "pki.hpp"

namespace fs = std::filesystem;

namespace gnc::security {

namespace {

constexpr const char* kFormat = "gnc-keystore 1";

bool valid_identity(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

void make_private_dir(const fs::path& d) {
  if (::mkdir(d.c_str(), 0700) != 0 && errno != EEXIST)
    throw std::runtime_error(d.string() + ": cannot create: " + std::strerror(errno));
  if (::chmod(d.c_str(), 0700) != 0) throw std::runtime_error(d.string() + ": chmod 0700: " + std::strerror(errno));
}

// A new file, 0600 whatever the umask, never through a symbolic link, never over an old one.
void write_private(const fs::path& p, const std::string& text) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error(p.string() + ": cannot create: " + std::strerror(errno));
  const bool ok = ::fchmod(fd, 0600) == 0 && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const int err = errno;
  ::close(fd);
  if (!ok) throw std::runtime_error(p.string() + ": cannot write: " + std::strerror(err));
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::invalid_argument(p.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void check_options(const KeystoreOptions& o) {
  if (o.grants.empty()) throw std::invalid_argument("keystore: no identities to create");
  std::set<std::string> names;
  for (const Grant& g : o.grants) {
    if (!valid_identity(g.identity))
      throw std::invalid_argument("keystore: identity name '" + g.identity +
                                  "' must be 1-64 letters, digits, '_' or '-'");
    if (!names.insert(g.identity).second) throw std::invalid_argument("keystore: identity '" + g.identity + "' twice");
  }
  if (o.domains.first < 0 || o.domains.last > 232 || o.domains.first > o.domains.last)
    throw std::invalid_argument("keystore: domains " + std::to_string(o.domains.first) + ".." +
                                std::to_string(o.domains.last) + " must lie in 0..232, first <= last");
  if (o.days < 1 || o.days > 3650) throw std::invalid_argument("keystore: days must be in 1..3650");
}

nlohmann::ordered_json grant_json(const Grant& g) {
  return {{"identity", g.identity}, {"publish", g.publish}, {"subscribe", g.subscribe}};
}

fs::path identity_dir(const fs::path& dir, const std::string& identity) { return dir / detail::kIdentities / identity; }

// A keystore file: a regular file (not a link), owned by this user, not readable by others.
void check_private_file(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) throw std::invalid_argument(p.string() + ": missing");
  if (!S_ISREG(st.st_mode)) throw std::invalid_argument(p.string() + ": not a regular file");
  if (st.st_uid != ::geteuid()) throw std::invalid_argument(p.string() + ": owned by another user");
  if (st.st_mode & 077)
    throw std::invalid_argument(p.string() + ": is readable or writable by other users (mode " +
                                std::to_string((st.st_mode >> 6) & 7) + std::to_string((st.st_mode >> 3) & 7) +
                                std::to_string(st.st_mode & 7) + "; must be 600)");
}

}  // namespace

const char* to_string(KeystoreKind k) { return k == KeystoreKind::Ephemeral ? "ephemeral" : "lasting"; }

const Grant* KeystoreInfo::grant(const std::string& identity) const {
  for (const Grant& g : grants)
    if (g.identity == identity) return &g;
  return nullptr;
}

void create_keystore(const fs::path& dir, const KeystoreOptions& o) {
  check_options(o);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  bool empty = !fs::exists(st) || fs::is_directory(st);
  if (fs::is_directory(st))
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      empty = empty && e.path().filename() == kLockFile;
  if (!empty)
    throw std::invalid_argument(dir.string() + ": exists and is not an empty folder (a keystore is never written over)");
  make_private_dir(dir);
  const long long now =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();

  const detail::Key ca_key = detail::new_p256_key();
  const detail::Cert ca = detail::new_ca_certificate(*ca_key, "gnc keystore CA", o.days);
  const long long not_before = now - 3600, not_after = detail::not_after(*ca);
  write_private(dir / detail::kCaCert, detail::cert_pem(*ca));
  if (o.kind == KeystoreKind::Lasting) write_private(dir / detail::kCaKey, detail::key_pem(*ca_key));
  write_private(dir / detail::kGovernance, detail::smime_sign(detail::governance_xml(o.domains), *ca, *ca_key));
  make_private_dir(dir / detail::kIdentities);
  nlohmann::ordered_json identities = nlohmann::ordered_json::array();
  for (const Grant& g : o.grants) {
    const fs::path d = identity_dir(dir, g.identity);
    make_private_dir(d);
    const detail::Key key = detail::new_p256_key();
    const detail::Cert cert = detail::new_leaf_certificate(*key, g.identity, *ca, *ca_key, o.days);
    write_private(d / detail::kKey, detail::key_pem(*key));
    write_private(d / detail::kCert, detail::cert_pem(*cert));
    const std::string xml = detail::permissions_xml(g, detail::subject_name(*cert), o.domains, not_before, not_after);
    write_private(d / detail::kPermissions, detail::smime_sign(xml, *ca, *ca_key));
    identities.push_back(grant_json(g));
  }
  const nlohmann::ordered_json marker = {{"format", kFormat},
                                         {"kind", to_string(o.kind)},
                                         {"domains", {o.domains.first, o.domains.last}},
                                         {"not_after", not_after},
                                         {"identities", identities}};
  write_private(dir / kMarkerFile, marker.dump(2) + "\n");
}

KeystoreInfo read_keystore(const fs::path& dir) {
  const fs::path marker = dir / kMarkerFile;
  if (!fs::is_directory(dir)) throw std::invalid_argument(dir.string() + ": no such keystore folder");
  if (!fs::exists(marker))
    throw std::invalid_argument(dir.string() + ": not a gnc keystore (no " + kMarkerFile +
                                "; create one with gnc security init)");
  KeystoreInfo info;
  try {
    check_private_file(marker);
    const nlohmann::json j = nlohmann::json::parse(read_text(marker));
    if (j.at("format") != kFormat) throw std::invalid_argument("format is not '" + std::string(kFormat) + "'");
    info.kind = j.at("kind") == "ephemeral" ? KeystoreKind::Ephemeral : KeystoreKind::Lasting;
    info.domains = {j.at("domains").at(0).get<int>(), j.at("domains").at(1).get<int>()};
    info.not_after = j.at("not_after").get<long long>();
    for (const auto& g : j.at("identities"))
      info.grants.push_back({g.at("identity").get<std::string>(), g.at("publish").get<std::vector<std::string>>(),
                             g.at("subscribe").get<std::vector<std::string>>()});
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(marker.string() + ": " + e.what());
  }
  check_private_file(dir / detail::kCaCert);
  check_private_file(dir / detail::kGovernance);
  for (const Grant& g : info.grants) {
    if (!valid_identity(g.identity)) throw std::invalid_argument(marker.string() + ": bad identity '" + g.identity + "'");
    for (const char* f : detail::kIdentityFiles) check_private_file(identity_dir(dir, g.identity) / f);
  }
  return info;
}

dds::SecurityFiles identity_files(const fs::path& dir, const std::string& identity) {
  const KeystoreInfo info = read_keystore(dir);
  if (!info.grant(identity)) {
    std::string names;
    for (const Grant& g : info.grants) names += (names.empty() ? "" : ", ") + g.identity;
    throw std::invalid_argument(dir.string() + ": keystore has no identity '" + identity + "' (it has " + names + ")");
  }
  const fs::path root = fs::absolute(dir).lexically_normal(), d = identity_dir(root, identity);
  dds::SecurityFiles f;
  f.identity = identity;
  f.ca = (root / detail::kCaCert).string();
  f.certificate = (d / detail::kCert).string();
  f.private_key = (d / detail::kKey).string();
  f.governance = (root / detail::kGovernance).string();
  f.permissions = (d / detail::kPermissions).string();
  return f;
}

}  // namespace gnc::security
